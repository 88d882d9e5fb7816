// A constant twist rolled out: straight lines and a quarter circle.

#include "lookout/planner/rollout.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lookout::planner {
namespace {

TEST(RolloutTest, StraightLineAtConstantSpeed) {
  // 0.5 m/s heading 90 degrees from (1, 1) for 2 s at 0.1 s: 21 poses, ends at (1, 2).
  const TimedTrajectory trajectory = rolloutTwist({1.0, 1.0, sim::kPi / 2}, {0.5, 0.0}, 2.0, 0.1);
  ASSERT_EQ(trajectory.size(), 21u);
  EXPECT_DOUBLE_EQ(trajectory.front().t, 0.0);
  EXPECT_NEAR(trajectory[10].pose.y, 1.5, 1e-12);
  EXPECT_NEAR(trajectory.back().pose.x, 1.0, 1e-12);
  EXPECT_NEAR(trajectory.back().pose.y, 2.0, 1e-12);
  EXPECT_NEAR(trajectory.back().t, 2.0, 1e-12);
}

TEST(RolloutTest, QuarterCircle) {
  // v = 1, w = 1 from the origin facing +x: a circle of radius 1 about (0, 1).
  // After pi/2 s the robot is at (1, 1) facing +y.
  const double quarter = sim::kPi / 2;
  const TimedTrajectory trajectory =
      rolloutTwist({0.0, 0.0, 0.0}, {1.0, 1.0}, quarter, quarter / 10);
  ASSERT_EQ(trajectory.size(), 11u);
  EXPECT_NEAR(trajectory.back().pose.x, 1.0, 1e-12);
  EXPECT_NEAR(trajectory.back().pose.y, 1.0, 1e-12);
  EXPECT_NEAR(trajectory.back().pose.yaw, quarter, 1e-12);
  for (const TimedPose& p : trajectory) {
    EXPECT_NEAR(std::hypot(p.pose.x, p.pose.y - 1.0), 1.0, 1e-12);
  }
}

TEST(RolloutTest, TurningInPlaceStaysPut) {
  const TimedTrajectory trajectory = rolloutTwist({2.0, 3.0, 0.0}, {0.0, 1.0}, 1.0, 0.5);
  ASSERT_EQ(trajectory.size(), 3u);
  EXPECT_DOUBLE_EQ(trajectory.back().pose.x, 2.0);
  EXPECT_DOUBLE_EQ(trajectory.back().pose.y, 3.0);
  EXPECT_NEAR(trajectory.back().pose.yaw, 1.0, 1e-12);
}

TEST(RolloutTest, NonFiniteInputGivesNoPoses) {
  EXPECT_TRUE(rolloutTwist({std::nan(""), 0.0, 0.0}, {1.0, 0.0}, 2.0, 0.1).empty());
  EXPECT_TRUE(rolloutTwist({0.0, 0.0, 0.0}, {std::nan(""), 0.0}, 2.0, 0.1).empty());
  EXPECT_TRUE(rolloutTwist({0.0, 0.0, 0.0}, {1.0, 0.0}, 2.0, 0.0).empty());
}

}  // namespace
}  // namespace lookout::planner
