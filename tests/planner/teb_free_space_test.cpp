// The band planner in free space: the planned and the driven time to the
// goal against the kinematic optimum worked out by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "lookout/planner/band/teb_planner.hpp"
#include "teb_loop_fixture.hpp"

namespace lookout::planner {
namespace {

using testing::boxWorld;
using testing::straightPath;

// Rest to rest over L metres with v_max = 0.7 m/s and a = 0.3 m/s^2 (the PR2):
// the ramp takes v/a = 2.333 s and v^2 / (2a) = 0.8167 m each way, the rest
// is cruised: T = 2 * 2.333 + (L - 1.633) / 0.7.
double trapezoidTime(double length) {
  const double v = 0.7, a = 0.3;
  return 2.0 * v / a + (length - v * v / a) / v;
}

TEST(TebFreeSpaceTest, TheKinematicOptimumByHand) {
  EXPECT_NEAR(trapezoidTime(3.0), 6.619, 1e-3);  // 4.667 + 1.367 / 0.7
  EXPECT_NEAR(trapezoidTime(5.0), 9.476, 1e-3);  // 4.667 + 3.367 / 0.7
}

TEST(TebFreeSpaceTest, FirstPlanToAGoalThreeMetresAheadTakesTheOptimumTime) {
  // Robot at rest at (1, 3) facing the goal (4, 3): the whole way is inside
  // the 3 m lookahead, so the band ends at the goal at rest. Its duration is
  // the trapezoid's 6.619 s, within 10 %.
  const sim::DistanceField field(boxWorld(10.0, 6.0, {}));
  const std::vector<Vec2> path = straightPath({1.0, 3.0}, {4.0, 3.0});
  TebPlanner planner(TebConfig{}, tebProfile("cohan-invisible"), testing::kPr2);
  LocalPlannerInput input;
  input.robot.pose = {1.0, 3.0, 0.0};
  input.goal = {4.0, 3.0, 0.0};
  input.global_path = &path;
  input.field = &field;
  const LocalPlannerOutput out = planner.plan(input);
  ASSERT_TRUE(out.ok) << planner.lastResult().status;
  const double duration = out.trajectory.back().t;
  EXPECT_NEAR(duration, trapezoidTime(3.0), 0.1 * trapezoidTime(3.0));
  EXPECT_NEAR(out.trajectory.back().pose.x, 4.0, 1e-9);
  // From rest the first command is small: at most a * dt_0 above zero.
  EXPECT_GE(out.command.v, 0.0);
  EXPECT_LE(out.command.v, 0.3 * planner.band().dts[0] + 0.02);
}

TEST(TebFreeSpaceTest, DrivenTimeToTheGoalIsWithinTenPercentOfTheOptimum) {
  // 5 m straight: T = 9.476 s by hand. The loop ends when the robot is within
  // 5 cm of the goal and (nearly) at rest.
  const sim::DistanceField field(boxWorld(10.0, 6.0, {}));
  testing::LoopSetup setup;
  setup.start = {1.0, 3.0, 0.0};
  setup.goal = {6.0, 3.0};
  setup.path = straightPath({1.0, 3.0}, {6.0, 3.0});
  setup.field = &field;
  TebPlanner planner(TebConfig{}, tebProfile("cohan-invisible"), testing::kPr2);
  const testing::LoopResult result = testing::runClosedLoop(planner, setup);
  ASSERT_FALSE(std::isnan(result.arrival_time)) << "did not arrive";
  EXPECT_EQ(result.failures, 0);
  RecordProperty("arrival_time_s", std::to_string(result.arrival_time));
  EXPECT_LE(result.arrival_time, 1.1 * trapezoidTime(5.0));
  EXPECT_GE(result.arrival_time, trapezoidTime(5.0) - 0.3);  // the limits cannot be beaten
  double max_v = 0.0;
  for (const auto& s : result.samples) max_v = std::max(max_v, s.v);
  EXPECT_LE(max_v, 0.7 + 1e-9);
}

}  // namespace
}  // namespace lookout::planner
