// The simple follower: pure pursuit values worked by hand, the limits, turn in
// place, the goal ramp, the human-ahead slow-down and stop, and a closed loop
// along an L-shaped path.

#include "lookout/planner/simple/simple_follower.hpp"

#include "lookout/sim/diff_drive.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lookout/planner/polyline.hpp"
#include "planner_test_maps.hpp"
#include "simple_follower_inputs.hpp"
#include "lookout/sim/config_error.hpp"

namespace lookout::planner {
namespace {

// Defaults: lookahead 0.8, max_forward 0.7, max_turn 1.2, turn in place beyond
// 60 degrees, goal_decel 0.25, slow 2.0 / stop 0.8 m surface to surface,
// corridor half-width robot radius 0.34 + margin 0.1 (+ the human's 0.3).

const std::vector<Vec2>& straightPath() {  // (0, 0) to (10, 0), every 0.1 m
  static const std::vector<Vec2> path = resamplePolyline({{0.0, 0.0}, {10.0, 0.0}}, 0.1);
  return path;
}

TEST(SimpleFollowerTest, OnTheLineItDrivesStraightAtFullSpeed) {
  // Carrot (0.8, 0) dead ahead; the goal ramp sqrt(2 * 0.25 * 10) = 2.24 does not bind.
  SimpleFollower follower({}, kPr2);
  const LocalPlannerOutput out = follower.plan(inputAt({0.0, 0.0, 0.0}, &straightPath()));
  EXPECT_TRUE(out.ok);
  EXPECT_EQ(out.mode, PlannerMode::Normal);
  EXPECT_DOUBLE_EQ(out.command.v, 0.7);
  EXPECT_DOUBLE_EQ(out.command.w, 0.0);
  // The plan: the command held for 2 s, every 0.1 s: 21 poses, 1.4 m ahead at the end.
  ASSERT_EQ(out.trajectory.size(), 21u);
  EXPECT_NEAR(out.trajectory.back().t, 2.0, 1e-12);
  EXPECT_NEAR(out.trajectory.back().pose.x, 1.4, 1e-12);
  EXPECT_NEAR(out.trajectory.back().pose.y, 0.0, 1e-12);
}

TEST(SimpleFollowerTest, OffsetPathGivesThePurePursuitArc) {
  // Path along y = 0.4, robot at the origin facing +x: projection (0, 0.4),
  // carrot (0.8, 0.4). Heading error atan2(0.4, 0.8), distance L = sqrt(0.8),
  // curvature 2 sin(alpha) / L = 2 * (0.4 / L) / L = 0.8 / 0.8 = 1.0 1/m,
  // so w = 0.7 * 1.0 = 0.7 rad/s.
  // (On a base that turns up fast; the slow base's cap is tested below.)
  const std::vector<Vec2> path = resamplePolyline({{0.0, 0.4}, {10.0, 0.4}}, 0.1);
  SimpleFollower follower({}, quickTurning());
  const LocalPlannerOutput out = follower.plan(inputAt({0.0, 0.0, 0.0}, &path));
  EXPECT_NEAR(out.command.v, 0.7, 1e-12);
  EXPECT_NEAR(out.command.w, 0.7, 1e-12);
}

TEST(SimpleFollowerTest, TightArcIsSlowedToTheTurnLimit) {
  // Path (0, 0) -> (0.3, 0.3), shorter than the lookahead: the carrot is its
  // end, 45 degrees off, L = 0.3 sqrt2 = 0.4243. Curvature 2 sin45 / L = 3.333.
  // The goal ramp allows sqrt(2 * 0.25 * 0.4243) = 0.46 m/s, which would turn at
  // 1.54 rad/s > 1.2: v = 1.2 / 3.333 = 0.36 m/s, w = 1.2 rad/s.
  // (A base that turns up fast, so that only the 1.2 rad/s limit binds.)
  const std::vector<Vec2> path{{0.0, 0.0}, {0.3, 0.3}};
  SimpleFollower follower({}, quickTurning());
  const LocalPlannerOutput out = follower.plan(inputAt({0.0, 0.0, 0.0}, &path));
  EXPECT_NEAR(out.command.v, 0.36, 1e-12);
  EXPECT_NEAR(out.command.w, 1.2, 1e-12);
}

TEST(SimpleFollowerTest, NinetyDegreesOffTurnsInPlace) {
  // Facing -y with the carrot at (0.8, 0): 90 degrees to the left. Turn in
  // place at 2.0 * pi/2 = 3.14 rad/s, clipped to 1.2 (on a base that turns up
  // fast, so that only the 1.2 rad/s limit binds).
  SimpleFollower follower({}, quickTurning());
  const LocalPlannerOutput left =
      follower.plan(inputAt({0.0, 0.0, -sim::kPi / 2}, &straightPath()));
  EXPECT_EQ(left.command.v, 0.0);
  EXPECT_DOUBLE_EQ(left.command.w, 1.2);
  // Facing +y: 90 degrees to the right.
  const LocalPlannerOutput right =
      follower.plan(inputAt({0.0, 0.0, sim::kPi / 2}, &straightPath()));
  EXPECT_EQ(right.command.v, 0.0);
  EXPECT_DOUBLE_EQ(right.command.w, -1.2);
  // 50 degrees off is under the 60-degree threshold: it drives on an arc.
  const LocalPlannerOutput arc =
      follower.plan(inputAt({0.0, 0.0, -50.0 * sim::kPi / 180.0}, &straightPath()));
  EXPECT_GT(arc.command.v, 0.0);
  EXPECT_GT(arc.command.w, 0.0);
}

TEST(SimpleFollowerTest, SlowsDownTowardsTheGoalAndStopsThere) {
  // 0.5 m before the end: v = sqrt(2 * 0.25 * 0.5) = 0.5 m/s.
  SimpleFollower follower({}, kPr2);
  const LocalPlannerOutput near = follower.plan(inputAt({9.5, 0.0, 0.0}, &straightPath()));
  EXPECT_NEAR(near.command.v, 0.5, 1e-12);
  // Within the 0.1 m tolerance: a stop, and that is a success.
  const LocalPlannerOutput there = follower.plan(inputAt({9.95, 0.0, 0.0}, &straightPath()));
  EXPECT_TRUE(there.ok);
  EXPECT_EQ(there.command.v, 0.0);
  EXPECT_EQ(there.command.w, 0.0);
  ASSERT_EQ(there.trajectory.size(), 21u);
  EXPECT_NEAR(there.trajectory.back().pose.x, 9.95, 1e-12);
}

TEST(SimpleFollowerTest, HumanAheadSlowsThenStopsTheRobot) {
  // Gap surface to surface = centre distance - 0.34 - 0.3.
  // Gap 1.0 m (human at x = 1.64): v = 0.7 * (1.0 - 0.8) / (2.0 - 0.8) = 0.1167.
  // Gap 0.5 m (x = 1.14): under the stop distance, v = 0.
  SimpleFollower follower({}, kPr2);
  LocalPlannerInput input = inputAt({0.0, 0.0, 0.0}, &straightPath());
  const double free_v = follower.plan(input).command.v;

  input.humans = {humanAt(1.64, 0.0)};
  const LocalPlannerOutput slowed = follower.plan(input);
  EXPECT_NEAR(slowed.command.v, 0.7 / 6.0, 1e-12);
  EXPECT_LT(slowed.command.v, free_v);

  input.humans = {humanAt(1.14, 0.0)};
  const LocalPlannerOutput stopped = follower.plan(input);
  EXPECT_EQ(stopped.command.v, 0.0);
  EXPECT_EQ(stopped.command.w, 0.0);
  EXPECT_TRUE(stopped.ok);

  // Two humans ahead: the nearer decides.
  input.humans = {humanAt(1.64, 0.0), humanAt(1.14, 0.0)};
  EXPECT_EQ(follower.plan(input).command.v, 0.0);
}

// Giving way, on a 12 x 4 m grid (0.05 m cells): the robot at (2, 2) facing
// +x on the path to (10, 2), a person standing at (3.14, 2): gap 3.14 - 2 -
// 0.34 - 0.3 = 0.5 m, under the 0.8 m stop distance, so the robot is held.
// Planned every 0.1 s from t = 0: held from 0, it backs away at 0.2 m/s
// (yield_speed, under max_backward 0.4) from t = 2.0 (yield_after) to 4.0
// (yield_time), waits from 4.0 to 6.0, and backs away again from 6.0. The
// checks stay a step or more away from those instants. (The person stands,
// so the follower would go round them: these tests switch that off,
// pass_still_speed 0, to test the backing away; going round is tested below.)

std::vector<double> speedsWhileHeld(const sim::DistanceField* field, const SimpleFollowerConfig& config) {
  static const std::vector<Vec2> path = resamplePolyline({{2.0, 2.0}, {10.0, 2.0}}, 0.1);
  SimpleFollower follower(config, kPr2);
  LocalPlannerInput input = inputAt({2.0, 2.0, 0.0}, &path);
  input.field = field;
  input.humans = {humanAt(3.14, 2.0)};
  std::vector<double> v;
  for (int k = 0; k <= 70; ++k) {
    input.time = 0.1 * k;
    const LocalPlannerOutput out = follower.plan(input);
    EXPECT_EQ(out.command.w, 0.0) << k;
    v.push_back(out.command.v);
  }
  return v;
}

TEST(SimpleFollowerTest, HeldByAPersonItBacksAwayThenWaitsAgain) {
  const sim::DistanceField field(testing::freeGrid(240, 80, 0.05));
  const std::vector<double> v = speedsWhileHeld(&field, noPassing());
  for (int k : {0, 10, 19, 41, 50, 58}) EXPECT_EQ(v[k], 0.0) << "t = " << 0.1 * k;
  for (int k : {21, 30, 38, 63, 70}) EXPECT_DOUBLE_EQ(v[k], -0.2) << "t = " << 0.1 * k;
}

TEST(SimpleFollowerTest, AWallBehindOrYieldAfterZeroKeepsItWaiting) {
  // A wall 0.5 m behind the centre (cells x in [26, 29]: x from 1.3 to 1.5 m):
  // 0.2 m/s for the 2 s horizon ends at x = 1.6, 0.1 m from the wall, less
  // than the radius 0.34 + margin 0.05, so it does not back away.
  sim::OccupancyGrid grid = testing::freeGrid(240, 80, 0.05);
  testing::occupy(grid, 26, 0, 29, 79);
  const sim::DistanceField walled(grid);
  for (double speed : speedsWhileHeld(&walled, noPassing())) EXPECT_EQ(speed, 0.0);
  // yield_after 0: the old behaviour, waiting for good.
  SimpleFollowerConfig never = noPassing();
  never.yield_after = 0.0;
  const sim::DistanceField open(testing::freeGrid(240, 80, 0.05));
  for (double speed : speedsWhileHeld(&open, never)) EXPECT_EQ(speed, 0.0);
}

TEST(SimpleFollowerTest, APersonWhereThePathTurnsAwayIsNotAhead) {
  // Path (0, 0) -> (2, 0) -> (2, 4), the robot at (1.2, 0) facing +x: the
  // carrot is the corner (2, 0), 0.8 m on, dead ahead. The way ahead is the
  // chord (1.2, 0) -> (2, 0), then the path up from the corner.
  const std::vector<Vec2> path = resamplePolyline({{0.0, 0.0}, {2.0, 0.0}, {2.0, 4.0}}, 0.1);
  SimpleFollower follower({}, kPr2);
  LocalPlannerInput input = inputAt({1.2, 0.0, 0.0}, &path);
  // A person at (3, -0.3), straight along the heading (0.3 m to the side, less
  // than the 0.74 m half-width) but past the turn: the nearest point of the
  // way is the corner, sqrt(1 + 0.09) = 1.044 m off. Not ahead: full speed
  // (the goal ramp allows sqrt(2 * 0.25 * 4.8) = 1.55 m/s).
  input.humans = {humanAt(3.0, -0.3)};
  EXPECT_DOUBLE_EQ(follower.plan(input).command.v, 0.7);
  // A person at (2.3, 1.0), 1 m to the side of the heading but 0.3 m from the
  // path after the turn: ahead. Gap sqrt(1.1^2 + 1^2) - 0.64 = 0.8866 m,
  // v = 0.7 * (0.8866 - 0.8) / 1.2.
  input.humans = {humanAt(2.3, 1.0)};
  EXPECT_NEAR(follower.plan(input).command.v, 0.7 * (std::hypot(1.1, 1.0) - 0.64 - 0.8) / 1.2, 1e-12);
}

TEST(SimpleFollowerTest, HumanBesideOrBehindDoesNotSlowTheRobot) {
  // The corridor's half-width for a 0.3 m human is 0.34 + 0.1 + 0.3 = 0.74 m.
  SimpleFollower follower({}, kPr2);
  LocalPlannerInput input = inputAt({0.0, 0.0, 0.0}, &straightPath());

  input.humans = {humanAt(1.5, 0.9)};  // 0.9 m to the side: outside
  EXPECT_DOUBLE_EQ(follower.plan(input).command.v, 0.7);
  input.humans = {humanAt(-1.0, 0.0)};  // behind
  EXPECT_DOUBLE_EQ(follower.plan(input).command.v, 0.7);

  // 0.7 m to the side is inside: gap = sqrt(1.5^2 + 0.7^2) - 0.64 = 1.0153 m,
  // v = 0.7 * (1.0153 - 0.8) / 1.2 = 0.1256 m/s.
  input.humans = {humanAt(1.5, 0.7)};
  EXPECT_NEAR(follower.plan(input).command.v, 0.7 * (std::hypot(1.5, 0.7) - 0.64 - 0.8) / 1.2,
              1e-12);
}

TEST(SimpleFollowerTest, CommandsStayWithinTheLimitsEverywhere) {
  // A sweep of poses round an L-shaped path, with and without a human near it.
  const std::vector<Vec2> path = resamplePolyline({{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}}, 0.1);
  SimpleFollower follower({}, kPr2);
  int checked = 0;
  for (double x = -1.0; x <= 5.0; x += 0.5) {
    for (double y = -1.0; y <= 5.0; y += 0.5) {
      for (int k = -8; k < 8; ++k) {
        LocalPlannerInput input = inputAt({x, y, k * sim::kPi / 8}, &path);
        if ((x + y) > 3.0) input.humans = {humanAt(x + 1.2, y)};
        const LocalPlannerOutput out = follower.plan(input);
        ASSERT_TRUE(std::isfinite(out.command.v) && std::isfinite(out.command.w));
        EXPECT_GE(out.command.v, 0.0);
        EXPECT_LE(out.command.v, 0.7);
        EXPECT_LE(std::abs(out.command.w), 1.2);
        EXPECT_EQ(out.trajectory.size(), 21u);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 13 * 13 * 16);
}

TEST(SimpleFollowerTest, MissingPathOrBadPoseGivesAStopNotANaN) {
  SimpleFollower follower({}, kPr2);
  const LocalPlannerOutput no_path = follower.plan(inputAt({1.0, 2.0, 0.0}, nullptr));
  EXPECT_FALSE(no_path.ok);
  EXPECT_EQ(no_path.command.v, 0.0);
  EXPECT_EQ(no_path.command.w, 0.0);
  ASSERT_EQ(no_path.trajectory.size(), 21u);  // standing at (1, 2) throughout
  EXPECT_EQ(no_path.trajectory.back().pose.x, 1.0);

  const std::vector<Vec2> empty;
  EXPECT_FALSE(follower.plan(inputAt({0.0, 0.0, 0.0}, &empty)).ok);

  const std::vector<Vec2> bad{{0.0, 0.0}, {std::nan(""), 1.0}};
  const LocalPlannerOutput bad_path = follower.plan(inputAt({0.0, 0.0, 0.0}, &bad));
  EXPECT_FALSE(bad_path.ok);
  EXPECT_EQ(bad_path.command.v, 0.0);

  const LocalPlannerOutput bad_pose =
      follower.plan(inputAt({std::nan(""), 0.0, 0.0}, &straightPath()));
  EXPECT_FALSE(bad_pose.ok);
  EXPECT_EQ(bad_pose.command.v, 0.0);
  EXPECT_EQ(bad_pose.command.w, 0.0);
  EXPECT_TRUE(bad_pose.trajectory.empty());
}

// Drives the follower's commands kinematically (x += v cos(yaw) dt, ...) at
// 10 Hz, integrated in 10 sub-steps, and returns the number of control steps
// it took to come to rest at the goal (or max_steps).
struct LoopResult {
  int steps = 0;
  Pose2 final_pose;
  double max_path_distance = 0.0;
  bool first_was_turn_in_place = false;
};

LoopResult driveClosedLoop(const std::vector<Vec2>& path, Pose2 pose, int max_steps) {
  SimpleFollower follower({}, kPr2);
  LoopResult result;
  const double dt = 0.1;
  for (result.steps = 0; result.steps < max_steps; ++result.steps) {
    const LocalPlannerOutput out = follower.plan(inputAt(pose, &path));
    EXPECT_TRUE(out.ok);
    EXPECT_LE(out.command.v, 0.7);
    EXPECT_LE(std::abs(out.command.w), 1.2);
    if (result.steps == 0)
      result.first_was_turn_in_place = out.command.v == 0.0 && out.command.w != 0.0;
    if (out.command.v == 0.0 && out.command.w == 0.0) break;  // arrived
    for (int k = 0; k < 10; ++k) {
      pose.x += out.command.v * std::cos(pose.yaw) * dt / 10;
      pose.y += out.command.v * std::sin(pose.yaw) * dt / 10;
      pose.yaw += out.command.w * dt / 10;
    }
    result.max_path_distance =
        std::max(result.max_path_distance, projectOntoPath(path, pose.position()).distance);
  }
  result.final_pose = pose;
  return result;
}

TEST(SimpleFollowerTest, ClosedLoopReachesTheEndOfAnLShapedPath) {
  // (0, 0) -> (4, 0) -> (4, 4): 8 m, 11.4 s at 0.7 m/s; allow 30 s. At the
  // corner pure pursuit cuts inside: a chord between two path points 0.8 m
  // apart along the path round a right angle passes at most 0.8 / (2 sqrt2) =
  // 0.28 m from the corner; 0.4 m leaves room for the arc's bulge.
  const std::vector<Vec2> path = resamplePolyline({{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}}, 0.1);
  const Vec2 goal(4.0, 4.0);

  const LoopResult ahead = driveClosedLoop(path, {0.0, 0.0, 0.0}, 300);
  EXPECT_LT(ahead.steps, 300);
  EXPECT_LE((ahead.final_pose.position() - goal).norm(), 0.3);
  EXPECT_LE(ahead.max_path_distance, 0.4);
  EXPECT_FALSE(ahead.first_was_turn_in_place);

  // Starting backwards: it turns in place first, then follows the same way.
  const LoopResult backwards = driveClosedLoop(path, {0.0, 0.0, sim::kPi}, 300);
  EXPECT_TRUE(backwards.first_was_turn_in_place);
  EXPECT_LT(backwards.steps, 300);
  EXPECT_LE((backwards.final_pose.position() - goal).norm(), 0.3);
}

TEST(SimpleFollowerTest, TurnInPlaceRateIsKeptStoppableAtTheCarrotsBearing) {
  // 90 degrees off on the PR2's base (0.4 rad/s^2): the fastest turn from which
  // it can still stop at the bearing is sqrt(2 * 0.4 * pi/2) = 1.1210 rad/s,
  // under the 1.2 rad/s limit.
  SimpleFollower follower({}, kPr2);
  const LocalPlannerOutput out = follower.plan(inputAt({0.0, 0.0, -sim::kPi / 2}, &straightPath()));
  EXPECT_EQ(out.command.v, 0.0);
  EXPECT_NEAR(out.command.w, std::sqrt(0.8 * sim::kPi / 2), 1e-9);
  // 70 degrees off: sqrt(2 * 0.4 * 1.2217) = 0.9886 rad/s.
  const LocalPlannerOutput less =
      follower.plan(inputAt({0.0, 0.0, -70.0 * sim::kPi / 180.0}, &straightPath()));
  EXPECT_NEAR(less.command.w, std::sqrt(0.8 * 70.0 * sim::kPi / 180.0), 1e-9);
  // On an arc: the offset path of OffsetPathGivesThePurePursuitArc, heading error
  // atan(0.5) = 0.4636 rad: w <= sqrt(0.8 * 0.4636) = 0.6090 rad/s < the 0.7 of
  // the arc at full speed, so v = 0.6090 / curvature 1.0 = 0.6090 m/s.
  const std::vector<Vec2> offset = resamplePolyline({{0.0, 0.4}, {10.0, 0.4}}, 0.1);
  const LocalPlannerOutput arc = follower.plan(inputAt({0.0, 0.0, 0.0}, &offset));
  EXPECT_NEAR(arc.command.w, std::sqrt(0.8 * std::atan(0.5)), 1e-9);
  EXPECT_NEAR(arc.command.v, std::sqrt(0.8 * std::atan(0.5)), 1e-9);
}

// Largest heading past the path's (+x) while turning from facing -y onto it, on
// a base with the PR2's 0.4 rad/s^2, planned at 10 Hz, integrated at 100 Hz.
double turnOvershoot(const sim::RobotDescription& robot, Pose2* final_pose) {
  SimpleFollower follower({}, robot);
  sim::DiffDrive base;
  Pose2 pose{0.0, 0.0, -sim::kPi / 2};
  double overshoot = 0.0;
  for (int step = 0; step < 100; ++step) {  // 10 s
    LocalPlannerInput input = inputAt(pose, &straightPath());
    input.robot.twist = base.applied();
    base.command(follower.plan(input).command);
    for (int k = 0; k < 10; ++k) {
      const Twist twist = base.step(0.01);
      pose.x += twist.v * std::cos(pose.yaw) * 0.01;
      pose.y += twist.v * std::sin(pose.yaw) * 0.01;
      pose.yaw += twist.w * 0.01;
      overshoot = std::max(overshoot, pose.yaw);
    }
  }
  *final_pose = pose;
  return overshoot;
}

TEST(SimpleFollowerTest, TurningInPlaceOnASlowBaseDoesNotOvershoot) {
  // A follower that thinks the base turns up at once crosses the bearing at up
  // to sqrt(2 * 0.4 * pi/2) = 1.12 rad/s and needs up to 1.12^2 / 0.8 = 1.57 rad
  // more to stop: it swings far past (over 0.5 rad). Knowing the base's 0.4
  // rad/s^2 it slows down on the way in; what is left is one control period of
  // lag and the pursuit arc back onto the path (the robot drifts below it while
  // it turns, so the carrot's bearing is above +x by up to atan(0.2 / 0.8)):
  // under 0.3 rad.
  Pose2 pose;
  EXPECT_GT(turnOvershoot(quickTurning(), &pose), 0.5);
  const double overshoot = turnOvershoot(kPr2, &pose);
  EXPECT_LT(overshoot, 0.3);
  EXPECT_NEAR(pose.y, 0.0, 0.1);  // it has settled onto the path
  EXPECT_GT(pose.x, 3.0);         // and is driving along it
}

TEST(SimpleFollowerTest, BadConfigurationIsRejected) {
  SimpleFollowerConfig zero_lookahead;
  zero_lookahead.lookahead = 0.0;
  EXPECT_THROW(SimpleFollower(zero_lookahead, kPr2), std::invalid_argument);
  SimpleFollowerConfig inverted;
  inverted.slow_distance = 0.5;  // below stop_distance 0.8
  EXPECT_THROW(SimpleFollower(inverted, kPr2), std::invalid_argument);
}

TEST(SimpleFollowerTest, ABadRobotIsRejectedNamingItsKey) {
  sim::RobotDescription robot;
  robot.radius = std::nan("");
  try {
    SimpleFollower follower({}, robot);
    FAIL() << "no exception for a NaN radius";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(e.field(), "robot.radius");
  }
  robot = kPr2;
  robot.limits.max_turn = 0.0;
  try {
    SimpleFollower follower({}, robot);
    FAIL() << "no exception for a zero turn rate";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(e.field(), "robot.limits.max_turn");
  }
}

}  // namespace
}  // namespace lookout::planner
