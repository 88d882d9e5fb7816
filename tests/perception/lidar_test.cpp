// The lidar: the paper's ray layout, ranges against distances worked out on
// paper (walls, a mounted sensor, humans as circles), occlusion, and noise and
// dropout drawn from the episode's generator.

#include "lookout/perception/lidar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

using sim::Vec2;
using test_worlds::kCell;

constexpr double kDeg = sim::kPi / 180.0;

// Distance from p along world angle a to the inside faces of the box
// [x0, x1] x [y0, y1] that contains p.
double distanceToBox(const Vec2& p, double a, double x0, double y0, double x1, double y1) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  double t = std::numeric_limits<double>::infinity();
  if (c > 1e-12) t = std::min(t, (x1 - p.x()) / c);
  if (c < -1e-12) t = std::min(t, (x0 - p.x()) / c);
  if (s > 1e-12) t = std::min(t, (y1 - p.y()) / s);
  if (s < -1e-12) t = std::min(t, (y0 - p.y()) / s);
  return t;
}

TEST(LidarTest, MapScanIsThePapersCustomLaser) {
  // 1081 rays over 270 degrees: -135 deg to +135 deg in steps of 0.25 deg, 7 m.
  const Lidar lidar(mapScanConfig());
  EXPECT_EQ(lidar.rays(), 1081);
  EXPECT_NEAR(lidar.angleMin(), -135.0 * kDeg, 1e-12);
  EXPECT_NEAR(lidar.angleIncrement(), 0.25 * kDeg, 1e-15);
  EXPECT_EQ(lidar.config().range_max, 7.0);
  EXPECT_EQ(lidar.config().range_noise_stddev, 0.0);
  EXPECT_EQ(lidar.config().dropout_probability, 0.0);
}

TEST(LidarTest, MapScanRangesEqualAnalyticDistancesInARoom) {
  // 6 x 4 m room, free interior [0.1, 5.9] x [0.1, 3.9], every wall face on a
  // cell boundary, so the grid range equals the distance to the face (the
  // spec asks for one cell; the faces being cell-aligned, it is exact).
  const GridRayCaster map(test_worlds::walledGrid(6.0, 4.0));
  const Lidar lidar(mapScanConfig());
  const Pose2 robot{2.0, 1.5, 0.3};
  const Scan scan = lidar.mapScan(map, robot);
  ASSERT_EQ(scan.ranges.size(), 1081u);
  EXPECT_TRUE(scan.hit_human.empty());
  for (int i = 0; i < 1081; ++i) {
    const double expected = std::min(7.0, distanceToBox(robot.position(), robot.yaw + scan.angle(i), 0.1, 0.1, 5.9, 3.9));
    ASSERT_NEAR(scan.ranges[i], expected, 1e-9) << "ray " << i;
  }
}

TEST(LidarTest, MountedSensorScansFromItsOwnPose) {
  // Mount (0.2, 0.1, 90 deg) on a robot at (2, 1.5) facing 0: the sensor sits
  // at (2.2, 1.6) facing +y. A full circle of 360 rays starts at -180 deg in
  // 1 deg steps, so sensor angle 0 is ray 180 and points along +y:
  // 3.9 - 1.6 = 2.3 m to the top face.
  LidarConfig config;
  config.rays = 360;
  config.fov = 2.0 * sim::kPi;
  config.range_max = 10.0;
  config.mount = Pose2{0.2, 0.1, 90.0 * kDeg};
  config.range_noise_stddev = 0.0;
  const Lidar lidar(config);
  const GridRayCaster map(test_worlds::walledGrid(6.0, 4.0));
  sim::Rng rng(1);
  const Scan scan = lidar.fullScan(map, Pose2{2.0, 1.5, 0.0}, {}, rng);
  EXPECT_NEAR(scan.sensor_pose.x, 2.2, 1e-12);
  EXPECT_NEAR(scan.sensor_pose.y, 1.6, 1e-12);
  EXPECT_NEAR(scan.sensor_pose.yaw, 90.0 * kDeg, 1e-12);
  EXPECT_NEAR(scan.angle_increment, 1.0 * kDeg, 1e-15);  // 360 equal steps, no doubled end
  EXPECT_NEAR(scan.ranges[180], 2.3, 1e-9);
  for (int i = 0; i < 360; ++i) {
    const double expected = distanceToBox(Vec2(2.2, 1.6), 90.0 * kDeg + scan.angle(i), 0.1, 0.1, 5.9, 3.9);
    ASSERT_NEAR(scan.ranges[i], expected, 1e-9) << "ray " << i;
  }
}

TEST(LidarTest, HumansAreExactCircles) {
  // Sensor at (5, 5) facing +x, human of radius 0.3 at (8, 5). On the ray at
  // angle a the hit is at t = 3 cos a - sqrt(0.09 - 9 sin^2 a): 2.7 m for
  // a = 0. The disc spans asin(0.3 / 3) = 5.739 deg either side, so the rays
  // at k * 0.25 deg with |k| <= 22 hit it: 45 rays.
  const GridRayCaster map(test_worlds::walledGrid(20.0, 20.0));
  LidarConfig config = mapScanConfig();
  config.range_max = 10.0;
  const Lidar lidar(config);
  sim::Rng rng(1);
  const Scan scan = lidar.fullScan(map, Pose2{5.0, 5.0, 0.0}, {HumanCircle{Vec2(8.0, 5.0), 0.3, 7}}, rng);
  int hits = 0;
  for (int i = 0; i < 1081; ++i) {
    const double a = scan.angle(i);
    if (scan.hit_human[i] == 0) {
      ++hits;
      ASSERT_NEAR(scan.ranges[i], 3.0 * std::cos(a) - std::sqrt(0.09 - 9.0 * std::sin(a) * std::sin(a)), 1e-12);
    }
  }
  EXPECT_EQ(hits, 45);
  EXPECT_EQ(scan.hit_human[540], 0);
  EXPECT_NEAR(scan.ranges[540], 2.7, 1e-12);
  EXPECT_EQ(scan.hit_human[540 + 23], -1);
}

TEST(LidarTest, WallsAndNearerHumansOcclude) {
  // Sensor at (2, 5) facing +x. Human 0 at (4, 5) hides human 1 at (6, 5)
  // (same bearing, smaller disc angle); human 2 at (9, 7) is behind a wall at
  // x in [7, 7.2) that covers y in [6, 8].
  sim::OccupancyGrid grid = test_worlds::walledGrid(20.0, 10.0);
  test_worlds::fillRect(grid, 7.0, 6.0, 7.2, 8.0);
  const GridRayCaster map(grid);
  LidarConfig config;
  config.range_noise_stddev = 0.0;
  const Lidar lidar(config);
  sim::Rng rng(1);
  const std::vector<HumanCircle> humans{{Vec2(4.0, 5.0), 0.3, 0}, {Vec2(6.0, 5.0), 0.3, 1}, {Vec2(9.0, 7.0), 0.3, 2}};
  const Scan scan = lidar.fullScan(map, Pose2{2.0, 5.0, 0.0}, humans, rng);
  int hits[3] = {0, 0, 0};
  for (int h : scan.hit_human) {
    if (h >= 0) ++hits[h];
  }
  EXPECT_GT(hits[0], 10);
  EXPECT_EQ(hits[1], 0);
  EXPECT_EQ(hits[2], 0);
  const int centre = nearestRay(scan, 0.0);
  EXPECT_NEAR(scan.ranges[centre], 1.7, 1e-12);  // 2.0 - 0.3
}

TEST(LidarTest, NoiseAndDropoutComeFromTheGenerator) {
  const GridRayCaster map(test_worlds::walledGrid(6.0, 4.0));
  LidarConfig config;
  config.range_noise_stddev = 0.05;
  const Lidar noisy(config);
  config.range_noise_stddev = 0.0;
  const Lidar exact(config);
  const Pose2 robot{3.0, 2.0, 0.0};
  sim::Rng a(42), b(42), c(43), unused(0);
  const Scan first = noisy.fullScan(map, robot, {}, a);
  const Scan again = noisy.fullScan(map, robot, {}, b);
  const Scan other = noisy.fullScan(map, robot, {}, c);
  const Scan truth = exact.fullScan(map, robot, {}, unused);
  EXPECT_EQ(first.ranges, again.ranges);  // same seed, same scan
  EXPECT_NE(first.ranges, other.ranges);
  // Every wall is within 10 m, so all 721 rays are noisy: the errors average
  // near 0 (standard error 0.05 / sqrt 721 = 0.0019) with a deviation near 0.05.
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < 721; ++i) {
    const double e = first.ranges[i] - truth.ranges[i];
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(sum / 721.0, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / 721.0), 0.05, 0.01);

  // Dropout 1: every ray reads range_max.
  config.dropout_probability = 1.0;
  const Scan dropped = Lidar(config).fullScan(map, robot, {HumanCircle{Vec2(4.0, 2.0), 0.3, 0}}, a);
  for (int i = 0; i < 721; ++i) {
    ASSERT_EQ(dropped.ranges[i], config.range_max);
    ASSERT_EQ(dropped.hit_human[i], -1);
  }
}

TEST(LidarTest, NearestRayAndBearing) {
  const GridRayCaster map(test_worlds::walledGrid(6.0, 4.0));
  const Scan scan = Lidar(mapScanConfig()).mapScan(map, Pose2{3.0, 2.0, 0.5});
  // -135 deg + 0.25 deg * i: 0 deg is ray 540, 10.1 deg rounds to ray 580.
  EXPECT_EQ(nearestRay(scan, 0.0), 540);
  EXPECT_EQ(nearestRay(scan, 10.1 * kDeg), 580);
  EXPECT_EQ(nearestRay(scan, 135.1 * kDeg), 1080);  // within half a step of the last ray
  EXPECT_EQ(nearestRay(scan, 136.0 * kDeg), -1);    // behind the robot
  EXPECT_EQ(nearestRay(scan, -180.0 * kDeg), -1);
  // A point straight ahead of a robot facing 0.5 rad has bearing 0.
  EXPECT_NEAR(bearingInScan(scan, Vec2(3.0 + std::cos(0.5), 2.0 + std::sin(0.5))), 0.0, 1e-12);
}

TEST(LidarTest, RejectsConfigsItCannotUse) {
  // The lidar's field list is its validator: the field and its rule.
  auto refused = [](const LidarConfig& config) { return test_worlds::refusedField<Lidar>(config); };
  EXPECT_EQ(refused(LidarConfig{}), "");
  EXPECT_EQ(refused(mapScanConfig()), "");
  LidarConfig config;
  config.rays = 0;
  EXPECT_EQ(refused(config), "lidar.rays");
  config.rays = 1;  // a single ray straight ahead is a layout the lidar handles
  EXPECT_EQ(refused(config), "");
  config.rays = 100001;
  EXPECT_EQ(refused(config), "lidar.rays");
  config = LidarConfig{};
  config.dropout_probability = 1.5;
  EXPECT_EQ(refused(config), "lidar.dropout_probability");
  config = LidarConfig{};
  config.range_max = std::nan("");
  EXPECT_EQ(refused(config), "lidar.range_max");
  config = LidarConfig{};
  config.fov = 2.0 * sim::kPi;  // a full circle, from radians: within the rule's (0, 360] degrees
  EXPECT_EQ(refused(config), "");
  config.fov = 2.1 * sim::kPi;
  EXPECT_EQ(refused(config), "lidar.fov_deg");
  config = LidarConfig{};
  config.mount.yaw = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refused(config), "lidar.mount");
  try {
    config = LidarConfig{};
    config.range_noise_stddev = -0.01;
    Lidar lidar(config);
    FAIL() << "no error";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(e.rule(), "must be between 0 and 10, got -0.01");
  }
}

}  // namespace
}  // namespace lookout::perception
