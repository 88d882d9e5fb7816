// The band: a fresh one along the path with a trapezoidal timing, the warm
// start that drops passed poses, and resizing with hysteresis.

#include "lookout/planner/band/band.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/planner/polyline.hpp"

namespace lookout::planner {
namespace {

const std::vector<Vec2> kPath = resamplePolyline({{0.0, 0.0}, {3.0, 0.0}}, 0.1);

TEST(BandTest, AFreshBandFollowsThePathEveryStep) {
  // Step max_forward * dt_ref = 0.7 * 0.3 = 0.21 m: points at 0.21 k for
  // k = 1..13 (2.73 m; the next, 2.94, is within half a step of the goal and
  // dropped), then the goal at 3.0: 15 poses.
  const Band band = initialBand({0.0, 0.0, 0.0}, kPath, {3.0, 0.0}, BandConfig{}, BandMotion{});
  ASSERT_EQ(band.size(), 15);
  EXPECT_NEAR(band.poses[1].x, 0.21, 1e-9);
  EXPECT_NEAR(band.poses[13].x, 2.73, 1e-9);
  EXPECT_NEAR(band.poses.back().x, 3.0, 1e-12);
  for (const Pose2& p : band.poses) {
    EXPECT_NEAR(p.y, 0.0, 1e-12);
    EXPECT_NEAR(p.yaw, 0.0, 1e-12);
  }
  EXPECT_EQ(band.dts.size(), 14u);
  EXPECT_NEAR(band.times.back(), band.duration(), 1e-12);
}

TEST(BandTest, TheFreshTimingIsATrapezoid) {
  // From rest, a = 0.3: after s metres v = sqrt(2 a s); the first step (0 to
  // 0.21 m) is taken at the mean of 0 and sqrt(0.126) = 0.355: dt = 0.21 /
  // 0.1775 = 1.183 s. In the middle (1.47 to 1.68 m) the speed is the limit
  // 0.7 (sqrt(2 * 0.3 * 1.47) = 0.94 > 0.7, and 1.32 m from the goal at rest
  // too): dt = 0.21 / 0.7 = 0.3 s.
  BandMotion motion;
  motion.end_at_rest = true;
  const Band band = initialBand({0.0, 0.0, 0.0}, kPath, {3.0, 0.0}, BandConfig{}, motion);
  EXPECT_NEAR(band.dts[0], 0.21 / (0.5 * std::sqrt(2.0 * 0.3 * 0.21)), 1e-9);
  EXPECT_NEAR(band.dts[7], 0.3, 1e-9);
}

TEST(BandTest, WarmStartDropsThePassedPosesAndShortensTheFirstInterval) {
  Band band = initialBand({0.0, 0.0, 0.0}, kPath, {3.0, 0.0}, BandConfig{}, BandMotion{});
  const int before = band.size();
  const double dt2 = band.dts[2];
  // The robot is now at x = 0.5: pose 2 (x = 0.42) is the nearest, poses 0
  // and 1 are dropped. The new first interval, 0.5 -> 0.63 instead of 0.42 ->
  // 0.63, keeps 0.13 / 0.21 of its time.
  ASSERT_TRUE(warmStartBand(band, {0.5, 0.0, 0.0}, {3.0, 0.0}, BandConfig{}));
  EXPECT_EQ(band.size(), before - 2);
  EXPECT_DOUBLE_EQ(band.poses[0].x, 0.5);
  EXPECT_NEAR(band.dts[0], dt2 * 0.13 / 0.21, 1e-9);
}

TEST(BandTest, WarmStartRefusesAGoalThatJumped) {
  Band band = initialBand({0.0, 0.0, 0.0}, kPath, {3.0, 0.0}, BandConfig{}, BandMotion{});
  EXPECT_TRUE(warmStartBand(band, {0.0, 0.0, 0.0}, {3.5, 0.0}, BandConfig{}));   // 0.5 <= 0.6
  EXPECT_FALSE(warmStartBand(band, {0.0, 0.0, 0.0}, {4.2, 0.0}, BandConfig{}));  // 0.7 > 0.6
  Band empty;
  EXPECT_FALSE(warmStartBand(empty, {0.0, 0.0, 0.0}, {3.0, 0.0}, BandConfig{}));
}

TEST(BandTest, ResizeSplitsLongAndMergesShortIntervalsWithHysteresis) {
  // dt_ref 0.3, hysteresis 0.1: 0.35 and 0.25 stay; 0.9 is split into
  // 0.45 + 0.45, each still above 0.4, split again into four of 0.225; 0.1
  // is merged with its neighbour.
  Band band;
  band.poses = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}};
  band.dts = {0.35, 0.25, 0.9, 0.1, 0.3};
  resizeBand(band, BandConfig{});
  for (double dt : band.dts) {
    EXPECT_GE(dt, 0.2 - 1e-12);
    EXPECT_LE(dt, 0.4 + 1e-12);
  }
  EXPECT_NEAR(band.duration(), 1.9, 1e-12);  // time is conserved
  EXPECT_NEAR(band.dts[0], 0.35, 1e-12);
  EXPECT_NEAR(band.dts[1], 0.25, 1e-12);
  EXPECT_NEAR(band.dts[2], 0.225, 1e-12);
  EXPECT_DOUBLE_EQ(band.poses.back().x, 5.0);
  EXPECT_NEAR(band.times.back(), 1.9, 1e-12);
}

TEST(BandTest, ResizeKeepsTheBoundsOnThePoseCount) {
  BandConfig config;
  config.max_poses = 4;
  Band band;
  band.poses = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  band.dts = {2.0, 2.0};
  resizeBand(band, config);
  EXPECT_EQ(band.size(), 4);
  Band tiny;
  tiny.poses = {{0, 0, 0}, {0.01, 0, 0}, {0.02, 0, 0}};
  tiny.dts = {0.05, 0.05};
  resizeBand(tiny, BandConfig{});  // min_poses 3: nothing to remove
  EXPECT_EQ(tiny.size(), 3);
}

}  // namespace
}  // namespace lookout::planner
