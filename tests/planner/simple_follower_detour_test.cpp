// The simple follower going round a standing person (the detour, by hand
// and in closed loop), pulling over for a person walking up, and the braking
// check of its admissible speed against the walls.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lookout/planner/polyline.hpp"
#include "lookout/planner/simple/simple_follower.hpp"
#include "lookout/sim/diff_drive.hpp"
#include "planner_test_maps.hpp"
#include "simple_follower_inputs.hpp"

namespace lookout::planner {
namespace {

// Going round, on a 12 x 4 m corridor (0.05 m cells, walls below y = 0.2
// and, unless moved, above y = 3.8): the path (1, 2) -> (11, 2), the robot
// at (2, 2) facing +x, a person standing at (3.3, 2.3): gap
// sqrt(1.3^2 + 0.3^2) - 0.64 = 0.694 m, under the stop distance.
// By hand: the person projects onto the path at x = 3.3 (arc 2.3 from the
// path's start; the robot's is 1.0), 0.3 m to its left. pass_distance d =
// 0.34 + 0.3 + 0.2 = 0.84 m. Left of them the robot's centre would be at
// y = 2 + 0.3 + 0.84 = 3.14 (offset +1.14), right of them at 2 + 0.3 - 0.84
// = 1.46 (offset -0.54). The right detour: full offset for x in
// [3.3 - 0.84, 3.3 + 0.84] = [2.46, 4.14], ramping in from the robot's x = 2
// (no room for the 0.54 m ramp before 2.46 - 0.54 = 1.92) and out over twice
// that, to 4.14 + 1.08 = 5.22. Clearance beside the person: 1.46 - 0.2 =
// 1.26 m on the right, 3.8 - 3.14 = 0.66 m on the left: the right is taken.
sim::OccupancyGrid corridorGrid(int top_row) {
  sim::OccupancyGrid grid = testing::freeGrid(240, 80, 0.05);
  testing::occupy(grid, 0, 0, 239, 3);          // y < 0.2
  testing::occupy(grid, 0, top_row, 239, 79);   // y >= top_row * 0.05
  return grid;
}

const std::vector<Vec2>& corridorPath() {
  static const std::vector<Vec2> path = resamplePolyline({{1.0, 2.0}, {11.0, 2.0}}, 0.1);
  return path;
}

TEST(SimpleFollowerTest, TheDetourRoundAStandingPersonTakesTheSideWithMoreRoom) {
  const sim::DistanceField field(corridorGrid(76));
  const PlannedHuman person = humanAt(3.3, 2.3);
  double pass_end = 0.0;
  const std::vector<Vec2> detour =
      passingDetour({2.0, 2.0}, corridorPath(), person, 0.34, {}, &field, &pass_end);
  ASSERT_FALSE(detour.empty());
  EXPECT_EQ(detour.front(), Vec2(2.0, 2.0));
  double nearest = 1e9;
  for (const Vec2& p : detour) {
    nearest = std::min(nearest, (p - person.position).norm());
    if (p.x() >= 2.46 - 1e-9 && p.x() <= 4.14 + 1e-9) {
      EXPECT_NEAR(p.y(), 1.46, 1e-9) << p.x();
    }
    if (p.x() > 4.14 && p.x() < 5.22) {  // the ramp out: 0.54 m over 1.08 m
      EXPECT_NEAR(p.y(), 1.46 + 0.54 * (p.x() - 4.14) / 1.08, 1e-9) << p.x();
    }
    if (p.x() >= 5.22 - 1e-9) {
      EXPECT_NEAR(p.y(), 2.0, 1e-9) << p.x();
    }
    if (p.x() > 2.0 && p.x() < 2.46) {  // the ramp in: 0.54 m over the 0.46 m from x = 2
      EXPECT_NEAR(p.y(), 2.0 - 0.54 * (p.x() - 2.0) / 0.46, 1e-9) << p.x();
    }
  }
  EXPECT_NEAR(nearest, 0.84, 1e-9);  // level with the person, beside them
  // On 3 m past the ramp back (x = 8.22), and pass_end is the length up to 5.22.
  EXPECT_NEAR(detour.back().x(), 8.22, 1e-9);
  const auto ramp_end =
      std::find_if(detour.begin(), detour.end(), [](const Vec2& p) { return p.x() > 5.22 - 1e-9; });
  ASSERT_NE(ramp_end, detour.end());
  EXPECT_NEAR(ramp_end->x(), 5.22, 1e-9);
  const std::vector<Vec2> to_end(detour.begin(), ramp_end + 1);
  EXPECT_NEAR(pass_end, polylineLength(to_end), 1e-9);

  // A wall above y = 1.6 on the right (cells y < 32 occupied): the right
  // detour would run 0.14 m into it, so the left one is taken.
  sim::OccupancyGrid low = corridorGrid(76);
  testing::occupy(low, 0, 0, 239, 31);
  const sim::DistanceField low_field(low);
  const std::vector<Vec2> left = passingDetour({2.0, 2.0}, corridorPath(), person, 0.34, {}, &low_field, nullptr);
  ASSERT_FALSE(left.empty());
  double highest = 0.0;
  for (const Vec2& p : left) highest = std::max(highest, p.y());
  EXPECT_NEAR(highest, 3.14, 1e-9);
  // And with the top wall down to y = 3.4 as well, 0.26 m from the left
  // detour's 3.14 (less than 0.34 + 0.05): neither side, no detour.
  sim::OccupancyGrid both = corridorGrid(68);
  testing::occupy(both, 0, 0, 239, 31);
  const sim::DistanceField both_field(both);
  EXPECT_TRUE(passingDetour({2.0, 2.0}, corridorPath(), person, 0.34, {}, &both_field, nullptr).empty());
  // No field, no detour.
  EXPECT_TRUE(passingDetour({2.0, 2.0}, corridorPath(), person, 0.34, {}, nullptr, nullptr).empty());
}

// The follower on the PR2's base (accelerations limited) round the person of
// the test above, planned at 10 Hz, integrated at 100 Hz, for 20 s: where it
// ends and how near it came to the person.
struct PassResult {
  Pose2 pose;
  double nearest = 1e9;
  double min_x = 1e9;
  double first_move = -1.0;  // s, first forward motion
};

PassResult driveRoundStandingPerson(const SimpleFollowerConfig& config, const sim::DistanceField& field) {
  SimpleFollower follower(config, kPr2);
  sim::DiffDrive base;
  Pose2 pose{2.0, 2.0, 0.0};
  PassResult result;
  const PlannedHuman person = humanAt(3.3, 2.3);
  for (int step = 0; step < 200; ++step) {
    LocalPlannerInput input = inputAt(pose, &corridorPath());
    input.time = 0.1 * step;
    input.field = &field;
    input.robot.twist = base.applied();
    input.humans = {person};
    const Twist command = follower.plan(input).command;
    if (command.v > 0.0 && result.first_move < 0.0) result.first_move = input.time;
    base.command(command);
    for (int k = 0; k < 10; ++k) {
      const Twist twist = base.step(0.01);
      pose.x += twist.v * std::cos(pose.yaw) * 0.01;
      pose.y += twist.v * std::sin(pose.yaw) * 0.01;
      pose.yaw += twist.w * 0.01;
      result.nearest = std::min(result.nearest, (pose.position() - person.position).norm());
      result.min_x = std::min(result.min_x, pose.x);
    }
  }
  result.pose = pose;
  return result;
}

TEST(SimpleFollowerTest, HeldByAStandingPersonItGoesRoundThemOnTheSideWithRoom) {
  const sim::DistanceField field(corridorGrid(76));
  // Held from t = 0 (the person 0.694 m away), it waits yield_after = 2 s,
  // then follows the detour: past the person (x > 5) and back on the path
  // (y within 0.1 m of 2) within the 20 s, never closer than the way's
  // half-width 0.74 m (centre to centre), never backwards.
  const PassResult passed = driveRoundStandingPerson(heldTwoSeconds(), field);
  EXPECT_NEAR(passed.first_move, 2.0, 1e-9);
  EXPECT_GT(passed.pose.x, 5.0);
  EXPECT_NEAR(passed.pose.y, 2.0, 0.1);
  EXPECT_GT(passed.nearest, 0.74);
  EXPECT_GE(passed.min_x, 2.0 - 1e-9);
  // With going round off it backs away instead and never gets past.
  const PassResult backed = driveRoundStandingPerson(noPassing(), field);
  EXPECT_LT(backed.pose.x, 2.0);
  EXPECT_LT(backed.min_x, 1.7);
  // With no room on either side it backs away too.
  sim::OccupancyGrid both = corridorGrid(68);
  testing::occupy(both, 0, 0, 239, 31);
  const sim::DistanceField both_field(both);
  EXPECT_LT(driveRoundStandingPerson(heldTwoSeconds(), both_field).pose.x, 2.0);
}

TEST(SimpleFollowerTest, APersonWalkingUpIsNotGoneRoundButPulledOverFor) {
  // The robot held at (2, 2) as above, planned every 0.1 s without moving.
  // The person standing at (3.3, 2.3): at t = 2.1 s (past yield_after) the
  // follower is on the detour, moving off to the right (v > 0, w < 0). The
  // person walking up at 0.3 m/s along -x instead (3.3 - 0.3 t): over the hold
  // it moved 0.3 m/s, not under pass_still_speed 0.25, so it is not gone
  // round (it is still held: at t = 2 s the gap is sqrt(0.7^2 + 0.3^2) - 0.64
  // = 0.12 m). It moved (-0.6, 0), towards the robot, and is 0.3 m to its
  // left, so the robot pulls over to the right: the spot (2 - a, 2 - a), a =
  // 1 m (clearance 0.8, its chord clear, 2.1 m from the person), 45 degrees
  // off its back at sqrt 2 m: curvature 2 sin 45 / sqrt 2 = 1, full speed
  // backwards, (-0.4, 0.4). Without pulling over it backs straight away at
  // -0.2 m/s.
  const sim::DistanceField field(corridorGrid(76));
  for (const double speed : {0.0, 0.3, -0.3}) {
    SimpleFollowerConfig config = heldTwoSeconds();
    config.pull_over = speed >= 0.0;
    SimpleFollower follower(config, kPr2);
    const double walk = std::abs(speed);
    LocalPlannerOutput out;
    for (int k = 0; k <= 21; ++k) {
      LocalPlannerInput input = inputAt({2.0, 2.0, 0.0}, &corridorPath());
      input.time = 0.1 * k;
      input.field = &field;
      PlannedHuman person = humanAt(3.3 - walk * input.time, 2.3);
      person.velocity = Vec2(-walk, 0.0);
      input.humans = {person};
      out = follower.plan(input);
      if (k < 20) {
        EXPECT_EQ(out.command.v, 0.0) << "speed " << speed << " t = " << input.time;
      }
    }
    if (speed == 0.0) {
      EXPECT_GT(out.command.v, 0.0);
      EXPECT_LT(out.command.w, 0.0);
    } else if (speed > 0.0) {
      EXPECT_NEAR(out.command.v, -0.4, 1e-12);
      EXPECT_NEAR(out.command.w, 0.4, 1e-12);
    } else {
      EXPECT_DOUBLE_EQ(out.command.v, -0.2);
      EXPECT_EQ(out.command.w, 0.0);
    }
  }
}

TEST(SimpleFollowerTest, PulledOverItFollowsAgainOnceThePersonTurnsBack) {
  // As above (the robot held at (2, 2), planned every 0.1 s without moving,
  // held 2 s): the person walks up along -x at 0.3 m/s from (3.3, 2.3), so
  // the robot pulls over at t = 2.0 and backs towards its spot at (-0.4,
  // 0.4). At t = 2.1 she is at (2.67, 2.3), 0.7341 m from the robot, the
  // nearest she comes: from then she walks back along +x at 0.3 m/s. She has
  // turned back once 0.5 m farther off, 1.2341 m: at x = 2 + sqrt(1.2341^2 -
  // 0.3^2) = 3.1971, t = 2.1 + 0.5271 / 0.3 = 3.857 s. So at t = 3.8 (x =
  // 3.18) the robot is still pulled over, and from t = 3.9 (x = 3.21) it
  // follows the path again, where she still stops it: her gap sqrt(1.21^2 +
  // 0.3^2) - 0.64 = 0.607 m is under the stop distance 0.8 (v = 0). With the
  // rule off (0) it stays pulled over, waiting for her to pass.
  const sim::DistanceField field(corridorGrid(76));
  for (const double turned_back : {0.5, 0.0}) {
    SimpleFollowerConfig config = heldTwoSeconds();
    config.pull_over_turned_back = turned_back;
    SimpleFollower follower(config, kPr2);
    for (int k = 0; k <= 45; ++k) {
      LocalPlannerInput input = inputAt({2.0, 2.0, 0.0}, &corridorPath());
      input.time = 0.1 * k;
      input.field = &field;
      const bool back = k > 21;
      PlannedHuman person = humanAt(back ? 2.67 + 0.3 * (input.time - 2.1) : 3.3 - 0.3 * input.time, 2.3);
      person.velocity = Vec2(back ? 0.3 : -0.3, 0.0);
      input.humans = {person};
      const Twist command = follower.plan(input).command;
      SCOPED_TRACE("turned_back " + std::to_string(turned_back) + " t = " + std::to_string(input.time));
      if (k >= 21 && (k <= 38 || turned_back == 0.0)) {
        EXPECT_NEAR(command.v, -0.4, 1e-12);
        EXPECT_NEAR(command.w, 0.4, 1e-12);
      } else if (k >= 39) {
        EXPECT_EQ(command.v, 0.0);
      }
    }
  }
}

TEST(SimpleFollowerTest, BrakingFromTheCommandIsCheckedAgainstTheWalls) {
  // A wall from x = 2 (cells x >= 40) on a 4 x 4 m grid; the robot at (1, 2)
  // facing it, clearance 1 m. Held 0.1 s, then braked at 0.3 m/s^2, both
  // integrated every 0.02 s (the speed updated, then the pose): from 0.5 m/s
  // 0.05 + 0.02 * sum_{k=1..83} (0.5 - 0.006 k) = 0.05 + 0.4117 = 0.4617 m,
  // ending 0.538 m from the wall, more than 0.34 + 0.05: clear. From 0.7 m/s
  // 0.07 + 0.02 * sum_{k=1..116} (0.7 - 0.006 k) = 0.07 + 0.8097 = 0.8797 m,
  // 0.120 m from the wall: not clear, whatever is commanded now (the base
  // cannot shed more than 0.03 m/s in the period).
  sim::OccupancyGrid grid = testing::freeGrid(80, 80, 0.05);
  testing::occupy(grid, 40, 0, 79, 79);
  const sim::DistanceField field(grid);
  const sim::DiffDriveLimits limits;
  const Pose2 facing{1.0, 2.0, 0.0};
  EXPECT_TRUE(brakingKeepsClear(facing, {0.5, 0.0}, {0.5, 0.0}, limits, 0.1, field, 0.39));
  EXPECT_FALSE(brakingKeepsClear(facing, {0.7, 0.0}, {0.7, 0.0}, limits, 0.1, field, 0.39));
  EXPECT_FALSE(brakingKeepsClear(facing, {0.7, 0.0}, {0.0, 0.0}, limits, 0.1, field, 0.39));
  // From rest anything is clear here: 0.7 commanded reaches 0.03 m/s in the
  // period and stops 2 mm on.
  EXPECT_TRUE(brakingKeepsClear(facing, {0.0, 0.0}, {0.7, 0.0}, limits, 0.1, field, 0.39));
  // Along the wall (facing +y, 1 m from it) at 0.7 m/s: clear.
  EXPECT_TRUE(brakingKeepsClear({1.0, 2.0, sim::kPi / 2}, {0.7, 0.0}, {0.7, 0.0}, limits, 0.1, field, 0.39));
}

}  // namespace
}  // namespace lookout::planner
