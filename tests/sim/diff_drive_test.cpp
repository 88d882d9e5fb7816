// The differential-drive base: clipping to the speed limits and the
// acceleration ramp, with the PR2 limits (0.7 / 0.4 m/s, 1.2 rad/s,
// 0.3 m/s^2, 0.4 rad/s^2).

#include "lookout/sim/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace lookout::sim {
namespace {

// From rest, v = 0.7 at 0.3 m/s^2 in steps of 0.1 s: +0.03 per step, so
// v_k = 0.03 k for k <= 23 (0.69); step 24 would give 0.72, held at 0.7.
TEST(DiffDriveTest, LinearRampFromRest) {
  DiffDrive base;
  base.command({0.7, 0.0});
  for (int k = 1; k <= 23; ++k) {
    EXPECT_NEAR(base.step(0.1).v, 0.03 * k, 1e-12) << "step " << k;
  }
  EXPECT_NEAR(base.step(0.1).v, 0.7, 1e-12);  // step 24
  EXPECT_NEAR(base.step(0.1).v, 0.7, 1e-12);  // stays
  EXPECT_DOUBLE_EQ(base.applied().w, 0.0);
}

// w = 1.0 at 0.4 rad/s^2, dt 0.1: +0.04 per step, 0.04 k up to k = 25 (1.0).
// Then a command of 0 brings it down by 0.04 per step: 0.96, 0.92, ...
TEST(DiffDriveTest, AngularRampUpAndDown) {
  DiffDrive base;
  base.command({0.0, 1.0});
  for (int k = 1; k <= 25; ++k) EXPECT_NEAR(base.step(0.1).w, 0.04 * k, 1e-12);
  EXPECT_NEAR(base.step(0.1).w, 1.0, 1e-12);
  base.command({0.0, 0.0});
  EXPECT_NEAR(base.step(0.1).w, 0.96, 1e-12);
  EXPECT_NEAR(base.step(0.1).w, 0.92, 1e-12);
}

TEST(DiffDriveTest, ClipsToSpeedLimits) {
  const DiffDrive base;
  const Twist back = base.clip({-1.0, -3.0});
  EXPECT_DOUBLE_EQ(back.v, -0.4);  // max_backward
  EXPECT_DOUBLE_EQ(back.w, -1.2);  // max_turn
  const Twist forward = base.clip({2.0, 3.0});
  EXPECT_DOUBLE_EQ(forward.v, 0.7);
  EXPECT_DOUBLE_EQ(forward.w, 1.2);
  const Twist inside = base.clip({0.5, -0.3});
  EXPECT_DOUBLE_EQ(inside.v, 0.5);
  EXPECT_DOUBLE_EQ(inside.w, -0.3);
}

// Commanding 2 rad/s ramps only up to the 1.2 limit: 30 steps of 0.04.
// Backwards -1 m/s ramps to -0.4 in 14 steps (-0.03 * 13 = -0.39, then -0.4).
TEST(DiffDriveTest, RampStopsAtTheClippedTarget) {
  DiffDrive base;
  base.command({-1.0, 2.0});
  for (int k = 1; k <= 13; ++k) base.step(0.1);
  EXPECT_NEAR(base.applied().v, -0.39, 1e-12);
  base.step(0.1);
  EXPECT_NEAR(base.applied().v, -0.4, 1e-12);
  for (int k = 15; k <= 40; ++k) base.step(0.1);
  EXPECT_NEAR(base.applied().w, 1.2, 1e-12);
  EXPECT_NEAR(base.applied().v, -0.4, 1e-12);
  EXPECT_DOUBLE_EQ(base.target().v, -1.0);  // the target is kept as given
}

TEST(DiffDriveTest, NonFiniteCommandMeansStop) {
  DiffDrive base;
  base.command({0.3, 0.2});
  for (int k = 0; k < 20; ++k) base.step(0.1);  // at 0.3 and 0.2
  base.command({std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()});
  EXPECT_DOUBLE_EQ(base.target().v, 0.0);
  EXPECT_DOUBLE_EQ(base.target().w, 0.0);
  EXPECT_NEAR(base.step(0.1).v, 0.27, 1e-12);  // decelerates, no jump
  for (int k = 0; k < 20; ++k) base.step(0.1);
  EXPECT_DOUBLE_EQ(base.applied().v, 0.0);
  EXPECT_DOUBLE_EQ(base.applied().w, 0.0);
  // A NaN time step changes nothing.
  EXPECT_DOUBLE_EQ(base.step(std::numeric_limits<double>::quiet_NaN()).v, 0.0);
}

// Applied v = 0.3 (10 steps of 0.03) at heading 90 deg: (0, 0.3).
TEST(DiffDriveTest, WorldVelocityFollowsHeading) {
  DiffDrive base;
  base.command({0.3, 0.0});
  for (int k = 0; k < 10; ++k) base.step(0.1);
  const Vec2 v = base.worldVelocity(kPi / 2);
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.3, 1e-12);
}

// From (0, 0) to (3, 4) then to (3, 5): 5 + 1 = 6 m.
TEST(DiffDriveTest, OdometryAddsDistance) {
  Odometry odometry;
  advanceOdometry(odometry, {3.0, 4.0, 0.5}, {0.2, 0.1});
  advanceOdometry(odometry, {3.0, 5.0, 0.6}, {0.3, 0.0});
  EXPECT_DOUBLE_EQ(odometry.distance, 6.0);
  EXPECT_DOUBLE_EQ(odometry.pose.yaw, 0.6);
  EXPECT_DOUBLE_EQ(odometry.twist.v, 0.3);
}

}  // namespace
}  // namespace lookout::sim
