// The band planner around what is in its way, in closed loop: a wall that
// juts into the path, a human standing on it, an invisible human at a corner
// (with and without its cost), and Pass Through's speed cap.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lookout/planner/band/teb_planner.hpp"
#include "teb_loop_fixture.hpp"

namespace lookout::planner {
namespace {

using testing::Box;
using testing::boxWorld;
using testing::LoopResult;
using testing::LoopSetup;
using testing::straightPath;

LoopSetup straightRun(const sim::DistanceField& field, double y, double x0, double x1) {
  LoopSetup setup;
  setup.start = {x0, y, 0.0};
  setup.goal = {x1, y};
  setup.path = straightPath({x0, y}, {x1, y});
  setup.field = &field;
  return setup;
}

TEST(TebAvoidanceTest, AWallInTheWayIsClearedByTheMinimumDistance) {
  // A wall from the bottom up to y = 2.9 at x in [4, 4.4]; the path runs along
  // y = 3.0, 0.1 m above its top, so the 0.34 m robot on the path would hit it.
  // Cleared by min_distance = 0.1 m: the robot's centre keeps >= 0.44 m from
  // the wall, so it passes the wall's top at y >= 3.34.
  const sim::DistanceField field(boxWorld(10.0, 6.0, {{4.0, 0.0, 4.4, 2.9}}));
  TebPlanner planner(TebConfig{}, tebProfile("smb"), testing::kPr2);
  const LoopResult result = runClosedLoop(planner, straightRun(field, 3.0, 1.0, 8.0));
  ASSERT_FALSE(std::isnan(result.arrival_time)) << "did not arrive";
  EXPECT_EQ(result.failures, 0);
  double least = 1e9;
  for (const auto& s : result.samples) least = std::min(least, field.clearance(s.pose.position()) - 0.34);
  EXPECT_GE(least, 0.1 - 0.005);  // soft penalty: 5 mm of slack, see obstacle_term.hpp
  EXPECT_LT(least, 0.4);          // and it did not wander off either
}

TEST(TebAvoidanceTest, AStandingHumanInTheWayIsPassedAtTheSafetyDistance) {
  // A human (r = 0.3) stands at (4.5, 3.05), just off the path y = 3.0. CoHAN's
  // safety distance 0.6 m surface to surface means centres >= 0.34 + 0.3 + 0.6
  // = 1.24 m apart.
  const sim::DistanceField field(boxWorld(10.0, 6.0, {}));
  LoopSetup setup = straightRun(field, 3.0, 1.0, 8.0);
  PlannedHuman human;
  human.id = 0;
  human.position = {4.5, 3.05};
  setup.humans.push_back(human);
  TebPlanner planner(TebConfig{}, tebProfile("cohan"), testing::kPr2);
  const LoopResult result = runClosedLoop(planner, setup);
  ASSERT_FALSE(std::isnan(result.arrival_time)) << "did not arrive";
  EXPECT_EQ(result.failures, 0);
  double least = 1e9;
  for (const auto& s : result.samples) least = std::min(least, (s.pose.position() - human.position).norm());
  EXPECT_GE(least - 0.34 - 0.3, 0.6 - 0.02);  // soft penalty: 2 cm of slack
}

// A corridor along x between y = 0 and a wall at y in [3, 3.2], the wall open
// at x in [5, 6.2] onto a room above; the path runs at y = 2.0, 1 m below the
// wall. The detector would put an invisible human just behind the corner
// (5, 3), 0.45 m (h_rad + eps) into the opening: (5.3, 3.45).
struct CornerRun {
  sim::DistanceField field{boxWorld(12.0, 7.0, {{0.0, 3.0, 5.0, 3.2}, {6.2, 3.0, 12.0, 3.2}})};
  Vec2 corner{5.0, 3.0};
  LoopResult run(const std::string& profile, const TebConfig& config = TebConfig{}) {
    LoopSetup setup = straightRun(field, 2.0, 1.0, 10.0);
    InvisibleHuman hidden;
    hidden.position = {5.3, 3.45};
    setup.invisible_humans.push_back(hidden);
    TebPlanner planner(config, tebProfile(profile), testing::kPr2);
    return runClosedLoop(planner, setup);
  }
  double closestToCorner(const LoopResult& r) const {
    double least = 1e9;
    for (const auto& s : r.samples) least = std::min(least, (s.pose.position() - corner).norm());
    return least;
  }
  // Mean speed while the robot is within 1 m (in x) of the corner.
  double speedAtCorner(const LoopResult& r) const {
    double sum = 0.0;
    int n = 0;
    for (const auto& s : r.samples) {
      if (std::abs(s.pose.x - corner.x()) <= 1.0) {
        sum += s.v;
        ++n;
      }
    }
    return n > 0 ? sum / n : 0.0;
  }
};

TEST(TebAvoidanceTest, AnInvisibleHumanAtACornerKeepsTheRobotFartherAndSlower) {
  // On the path the robot's surface is |(5.3, 2) - (5.3, 3.45)| - 0.34 - 0.3 =
  // 0.81 m from the hidden human's disc: V / d = 1.5 / 0.81 = 1.85 within the
  // reaction time, far above the threshold 0.8, so cohan-invisible must bend
  // away from the corner and, since the cost falls with the pose's time
  // (V - a dt_n), slow down there. cohan does not know the human is there.
  CornerRun corner;
  const LoopResult with = corner.run("cohan-invisible");
  const LoopResult without = corner.run("cohan");
  ASSERT_FALSE(std::isnan(with.arrival_time));
  ASSERT_FALSE(std::isnan(without.arrival_time));
  // Without the term it stays on the path: sqrt(0^2 + 1^2) = 1 m from the corner.
  EXPECT_NEAR(corner.closestToCorner(without), 1.0, 0.05);
  EXPECT_GT(corner.closestToCorner(with), corner.closestToCorner(without) + 0.05);
  std::printf("corner: closest %.3f / %.3f m, speed %.3f / %.3f m/s (with / without)\n",
              corner.closestToCorner(with), corner.closestToCorner(without), corner.speedAtCorner(with),
              corner.speedAtCorner(without));
  EXPECT_LT(corner.speedAtCorner(with), corner.speedAtCorner(without) - 0.05);
  // Both in "normal" mode throughout (no passage was reported).
  for (const auto& out : with.outputs) EXPECT_NE(out.mode, PlannerMode::PassThrough);
}

TEST(TebAvoidanceTest, TheStoppingFormulationActsFartherOutAndNeverFreezes) {
  // The "stopping" form, threshold 1: at 0.7 m/s the robot's stopping way
  // 1.5 (0.5 + 0.7 / 0.6) = 2.5 m is over the gap within 2.5 m of the hidden
  // human's disc (the paper's form, at its 0.8, only within 1.9 m; at 0.5,
  // which reaches 3 m, it stops the robot short of the corner). It must keep
  // the robot at least 10 cm farther from the corner than cohan (1 m) and at
  // least 0.1 m/s slower there (cohan: about 0.69 m/s), and still arrive
  // within 1.6 times cohan's time.
  TebConfig config;
  config.invisible_human.formulation = planner::InvisibleHumanFormulation::Stopping;
  CornerRun corner;
  const LoopResult with = corner.run("cohan-invisible", config);
  const LoopResult without = corner.run("cohan");
  ASSERT_FALSE(std::isnan(with.arrival_time)) << "froze or crawled";
  ASSERT_FALSE(std::isnan(without.arrival_time));
  std::printf("stopping: closest %.3f / %.3f m, speed %.3f / %.3f m/s, arrival %.1f / %.1f s\n",
              corner.closestToCorner(with), corner.closestToCorner(without), corner.speedAtCorner(with),
              corner.speedAtCorner(without), with.arrival_time, without.arrival_time);
  EXPECT_GT(corner.closestToCorner(with), corner.closestToCorner(without) + 0.1);
  EXPECT_LT(corner.speedAtCorner(with), corner.speedAtCorner(without) - 0.1);
  EXPECT_LT(with.arrival_time, 1.6 * without.arrival_time);
  for (const auto& out : with.outputs) EXPECT_NE(out.mode, PlannerMode::PassThrough);
}

TEST(TebAvoidanceTest, PassThroughCapsTheSpeed) {
  // A door reported while t < 5 s (last at t = 4.9 s): Pass Through holds 3 s
  // after the last report, so up to t = 7.9 s every command is at most
  // 0.3 m/s (the paper's cap), and the robot still moves (no freezing). Then
  // the mode is normal again and the robot speeds up.
  const sim::DistanceField field(boxWorld(12.0, 6.0, {}));
  LoopSetup setup = straightRun(field, 3.0, 1.0, 10.0);
  setup.passage = perception::PassageKind::Door;
  setup.passage_until = 5.0;
  TebPlanner planner(TebConfig{}, tebProfile("cohan-invisible"), testing::kPr2);
  const LoopResult result = runClosedLoop(planner, setup);
  ASSERT_FALSE(std::isnan(result.arrival_time));
  double fastest_capped = 0.0, fastest_after = 0.0;
  for (std::size_t i = 0; i < result.outputs.size(); ++i) {
    const double t = 0.1 * static_cast<double>(i);
    const LocalPlannerOutput& out = result.outputs[i];
    if (t <= 7.9 + 1e-9) {
      EXPECT_EQ(out.mode, PlannerMode::PassThrough) << "t = " << t;
      EXPECT_LE(out.command.v, 0.3 + 1e-12) << "t = " << t;
      fastest_capped = std::max(fastest_capped, out.command.v);
    } else {
      EXPECT_NE(out.mode, PlannerMode::PassThrough) << "t = " << t;
      fastest_after = std::max(fastest_after, out.command.v);
    }
  }
  EXPECT_GT(fastest_capped, 0.25);  // moving, not frozen
  EXPECT_GT(fastest_after, 0.5);    // the cap is lifted after the hold
}

}  // namespace
}  // namespace lookout::planner

namespace lookout::planner {
namespace {

TEST(TebAvoidanceTest, InPassThroughTheInvisibleHumanCostActsOnlyWhenKeptOn) {
  // The corner run with a door reported all the way (Pass Through
  // throughout, 0.3 m/s). The paper switches the invisible-human cost off
  // there, so the robot keeps to the path: 1 m from the corner, as cohan.
  // With invisible_cost_in_pass_through the hidden human at (5.3, 3.45)
  // pushes it away as in normal mode: at least 5 cm farther.
  CornerRun corner;
  auto run = [&](bool keep_on) {
    LoopSetup setup = straightRun(corner.field, 2.0, 1.0, 10.0);
    InvisibleHuman hidden;
    hidden.position = {5.3, 3.45};
    setup.invisible_humans.push_back(hidden);
    setup.passage = perception::PassageKind::Door;
    setup.time_limit = 60.0;
    TebConfig config;
    config.modes.invisible_cost_in_pass_through = keep_on;
    TebPlanner planner(config, tebProfile("cohan-invisible"), testing::kPr2);
    return runClosedLoop(planner, setup);
  };
  const LoopResult off = run(false);
  const LoopResult on = run(true);
  ASSERT_FALSE(std::isnan(off.arrival_time));
  ASSERT_FALSE(std::isnan(on.arrival_time));
  for (const auto& out : on.outputs) EXPECT_EQ(out.mode, PlannerMode::PassThrough);
  EXPECT_NEAR(corner.closestToCorner(off), 1.0, 0.05);
  EXPECT_GT(corner.closestToCorner(on), corner.closestToCorner(off) + 0.05);
}

}  // namespace
}  // namespace lookout::planner
