// Algorithm 1 on worlds whose answer is worked out on paper, the code's
// options, and its two guarantees (hidden from the robot, clear of the map)
// over random poses on the repository's floor plans (tests/fixtures/maps).

#include "lookout/perception/invisible_humans.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/perception/lidar.hpp"
#include "lookout/sim/ros_map.hpp"
#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

using sim::Vec2;

// A corridor y in [0.1, 2.0] along x, closed by solid blocks above it except
// for a side corridor x in [4, 5] opening upwards.
sim::OccupancyGrid sideOpeningGrid(double opening_end = 5.0) {
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 0.0, 2.0, 4.0, 6.0);
  test_worlds::fillRect(grid, opening_end, 2.0, 10.0, 6.0);
  return grid;
}

PerceptionResult detectAt(const sim::OccupancyGrid& grid, const Pose2& robot, const InvisibleHumanConfig& config = {}) {
  const sim::DistanceField field(grid);
  PerceptionResult result;
  result.map_scan = Lidar(mapScanConfig()).mapScan(GridRayCaster(grid), robot);
  InvisibleHumanDetector(config).detect(result.map_scan, field, result);
  return result;
}

// The side opening seen from (1, 1) facing +x (rays at -135 + 0.25 i deg).
// The opening's near edge (4, 2) is at atan(1 / 3) = 18.435 deg. Ray 614
// (18.5 deg) still meets the block's lower face y = 2 at
// x = 1 + 1 / tan 18.5 = 3.988685 (range 3.151545): V1. Ray 613 (18.25 deg)
// passes the opening and meets the far side x = 5 at
// y = 1 + 4 tan 18.25 = 2.319002: V2, 1.060434 away, more than 0.5 m. No other
// neighbouring rays in front are 0.5 m apart within 5 m (the corridor walls
// are 0.9 and 1 m to the side), so this is the one corner.
// V1's ray comes after V2's, so the hidden side is left of V1 -> V2:
// u = (0.953680, 0.300822), n = (-0.300822, 0.953680), d = 0.3 + 0.15, and
// H(s) = V1 + s u + 0.45 n = (3.853315 + 0.953680 s, 2.429156 + 0.300822 s):
//   s = 0:   (3.8533, 2.4292) inside the block x < 4           -> on
//   s = 0.2: (4.0441, 2.4893) 0.044 from the face x = 4 (< 0.3) -> on
//   s = 0.4: (4.2348, 2.5495) 0.235 from it                     -> on
//   s = 0.6: (4.4255, 2.6096) 0.426 from x = 4, 0.574 from x = 5: clear;
//            bearing 25.17 deg, ray 641 (25.25 deg) meets y = 2 at 2.342 m,
//            H is 3.785 m away: hidden. Found; it faces the robot:
//            yaw = atan2(1 - 2.6096, 1 - 4.4255) = -2.702315.
TEST(InvisibleHumansTest, SideOpeningGivesOneCornerAtItsEdgeAndOneHuman) {
  const PerceptionResult r = detectAt(sideOpeningGrid(), Pose2{1.0, 1.0, 0.0});
  ASSERT_EQ(r.corners.size(), 1u);
  EXPECT_EQ(r.corners[0].ray, 614);
  EXPECT_EQ(r.corners[0].far_ray, 613);
  EXPECT_NEAR(r.corners[0].v1.x(), 3.988685, 1e-6);
  EXPECT_NEAR(r.corners[0].v1.y(), 2.0, 1e-9);
  EXPECT_NEAR(r.corners[0].v2.x(), 5.0, 1e-9);
  EXPECT_NEAR(r.corners[0].v2.y(), 2.319002, 1e-6);

  ASSERT_EQ(r.invisible_humans.size(), 1u);
  const InvisibleHuman& h = r.invisible_humans[0];
  EXPECT_NEAR(h.position.x(), 4.425523, 1e-6);
  EXPECT_NEAR(h.position.y(), 2.609649, 1e-6);
  EXPECT_NEAR(h.yaw, -2.702315, 1e-6);
  EXPECT_EQ(h.radius, 0.3);
  EXPECT_EQ(h.corner, 0);
}

TEST(InvisibleHumansTest, HiddenSideIsAwayFromTheRobotForAnOpeningOnTheRight) {
  // The same world mirrored top to bottom (cell row cy -> 59 - cy, y -> 6 - y)
  // with the robot at (1, 5): the corner's ray is now 1080 - 614 = 466 and
  // V2's 467, V1's ray comes first, the hidden side is the right of V1 -> V2,
  // and the human is the mirror image (4.425523, 6 - 2.609649 = 3.390351).
  const sim::OccupancyGrid upright = sideOpeningGrid();
  sim::OccupancyGrid grid(upright.width(), upright.height(), upright.resolution(), upright.origin());
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) grid.set(cx, cy, upright.at(cx, grid.height() - 1 - cy));
  }
  const PerceptionResult r = detectAt(grid, Pose2{1.0, 5.0, 0.0});
  ASSERT_EQ(r.corners.size(), 1u);
  EXPECT_EQ(r.corners[0].ray, 466);
  EXPECT_EQ(r.corners[0].far_ray, 467);
  ASSERT_EQ(r.invisible_humans.size(), 1u);
  EXPECT_NEAR(r.invisible_humans[0].position.x(), 4.425523, 1e-6);
  EXPECT_NEAR(r.invisible_humans[0].position.y(), 3.390351, 1e-6);
}

TEST(InvisibleHumansTest, TheCodesOffsetPutsTheHumanCloserToTheGap) {
  // epsilon = 0 (code): d = 0.3, H(s) = V1 + s u + 0.3 n
  //   = (3.898438 + 0.953680 s, 2.286104 + 0.300822 s):
  //   s = 0.4: (4.2799, 2.4064), 0.280 from x = 4 -> on;
  //   s = 0.6: (4.4706, 2.4666), 0.471 from x = 4, bearing 22.91 deg, ray at
  //            23.0 deg meets y = 2 at 2.559 m < 3.768 m: hidden. Found.
  InvisibleHumanConfig config;
  config.epsilon = 0.0;
  const PerceptionResult r = detectAt(sideOpeningGrid(), Pose2{1.0, 1.0, 0.0}, config);
  ASSERT_EQ(r.invisible_humans.size(), 1u);
  EXPECT_NEAR(r.invisible_humans[0].position.x(), 4.470646, 1e-6);
  EXPECT_NEAR(r.invisible_humans[0].position.y(), 2.466597, 1e-6);
}

TEST(InvisibleHumansTest, NoHumanWhereNoDiscFitsBehindTheCorner) {
  // A niche x in [4, 4.5] instead of the side corridor. V1 is the same
  // (3.988685, 2); ray 613 now meets x = 4.5 at y = 1 + 3.5 tan 18.25 = 2.154127,
  // 0.533 m away: still a corner. But a 0.3 m disc needs 0.6 m between the
  // niche's walls, so every H overlaps the map until P is past V2.
  const PerceptionResult r = detectAt(sideOpeningGrid(4.5), Pose2{1.0, 1.0, 0.0});
  ASSERT_EQ(r.corners.size(), 1u);
  EXPECT_NEAR(r.corners[0].v2.y(), 2.154127, 1e-6);
  EXPECT_TRUE(r.invisible_humans.empty());
}

TEST(InvisibleHumansTest, OpenRoomGivesNothing) {
  // A 6 x 6 m room: from inside, every wall is continuous (consecutive rays
  // land at most a few centimetres apart), so there is no gap and no corner.
  const sim::OccupancyGrid room = test_worlds::walledGrid(6.0, 6.0);
  for (const Pose2 robot : {Pose2{3.0, 3.0, 0.0}, Pose2{2.0, 2.5, 1.0}, Pose2{4.0, 1.0, 2.5}}) {
    const PerceptionResult r = detectAt(room, robot);
    EXPECT_TRUE(r.corners.empty());
    EXPECT_TRUE(r.invisible_humans.empty());
  }
}

TEST(InvisibleHumansTest, GapsAreEuclideanByDefaultAndPerAxisInTheCodesTest) {
  // A hand-made scan from the origin facing +x, 3 m everywhere except ray 721
  // (45.25 deg) at 3.566 m. Ray 720 (45 deg) ends at (2.121320, 2.121320), ray
  // 721 at (3.566 cos 45.25, 3.566 sin 45.25) = (2.510517, 2.532521): 0.389196
  // and 0.411201 apart along x and y, 0.566180 in all. The paper's Euclidean test sees a gap on each side of ray
  // 721 (V1 on rays 720 and 722, both 3 m away); the code's per-axis test
  // (|dx| or |dy| at least 0.5) sees none.
  Scan scan;
  scan.angle_min = -135.0 * sim::kPi / 180.0;
  scan.angle_increment = 0.25 * sim::kPi / 180.0;
  scan.range_max = 7.0;
  scan.ranges.assign(1081, 3.0);
  scan.ranges[721] = 3.566;
  const auto corners = InvisibleHumanDetector().findCorners(scan);
  ASSERT_EQ(corners.size(), 2u);
  EXPECT_EQ(corners[0].ray, 720);
  EXPECT_EQ(corners[0].far_ray, 721);
  EXPECT_NEAR(corners[0].v1.x(), 2.121320, 1e-6);
  EXPECT_NEAR(corners[0].v2.x(), 2.510517, 1e-6);
  EXPECT_NEAR(corners[0].v2.y(), 2.532521, 1e-6);
  EXPECT_EQ(corners[1].ray, 722);
  EXPECT_EQ(corners[1].far_ray, 721);
  InvisibleHumanConfig code;
  code.code_gap_test = true;
  EXPECT_TRUE(InvisibleHumanDetector(code).findCorners(scan).empty());
  // Past the detection radius: with every range 5.5 m and ray 721 at 6.5 m,
  // the nearer ends are 5.5 m away, beyond 5 m: no corner.
  scan.ranges.assign(1081, 5.5);
  scan.ranges[721] = 6.5;
  EXPECT_TRUE(InvisibleHumanDetector().findCorners(scan).empty());
}

TEST(InvisibleHumansTest, RejectsConfigsItCannotUse) {
  auto refused = [](const InvisibleHumanConfig& config) {
    return test_worlds::refusedField<InvisibleHumanDetector>(config);
  };
  EXPECT_EQ(refused(InvisibleHumanConfig{}), "");
  InvisibleHumanConfig config;
  config.alpha = 0.0;
  EXPECT_EQ(refused(config), "invisible_humans.alpha");
  config = InvisibleHumanConfig{};
  config.human_radius = -0.3;
  EXPECT_EQ(refused(config), "invisible_humans.human_radius");
  config = InvisibleHumanConfig{};
  config.front_half_angle = 1.01 * sim::kPi;  // more than the whole half circle
  EXPECT_EQ(refused(config), "invisible_humans.front_half_angle_deg");
  config.front_half_angle = 1.3;  // the reference code's
  EXPECT_EQ(refused(config), "");
  config = InvisibleHumanConfig{};
  config.epsilon = 0.0;  // the reference code's d = h_rad
  config.walk_start = config.human_radius;
  EXPECT_EQ(refused(config), "");
  config.walk_start = -0.1;
  EXPECT_EQ(refused(config), "invisible_humans.walk_start");
}

TEST(InvisibleHumansTest, OnTheTestMapsEveryHumanIsHiddenAndClearOfTheMap) {
  // 400 random poses per floor plan where a 0.34 m robot fits. Every corner
  // obeys the corner rules; every invisible human's disc is clear of the map
  // (clearance >= h_rad) and the robot cannot see it: not by the map scan's
  // ray nearest its bearing (the paper's test), nor by a ray cast exactly at
  // its centre.
  const Lidar lidar(mapScanConfig());
  const InvisibleHumanDetector detector;
  for (const auto& path : test_worlds::testMapPaths()) {
    const sim::OccupancyGrid grid = sim::loadRosMap(path);
    const sim::DistanceField field(grid);
    const GridRayCaster caster(grid);
    sim::Rng rng(21);
    int humans = 0;
    for (int poses = 0; poses < 400;) {
      const Vec2 at = test_worlds::randomPointOn(grid, rng);
      const Pose2 robot{at.x(), at.y(), rng.uniform(-sim::kPi, sim::kPi)};
      if (field.clearance(robot.position()) < 0.34) continue;
      ++poses;
      PerceptionResult r;
      r.map_scan = lidar.mapScan(caster, robot);
      detector.detect(r.map_scan, field, r);
      for (const CornerPair& c : r.corners) {
        ASSERT_LE((c.v1 - robot.position()).norm(), 5.0 + 1e-9);
        ASSERT_GT((c.v2 - c.v1).norm(), 0.5);
        ASSERT_LT(std::abs(r.map_scan.angle(c.ray)), 0.5 * sim::kPi);
        ASSERT_EQ(std::abs(c.ray - c.far_ray), 1);
      }
      for (const InvisibleHuman& h : r.invisible_humans) {
        ++humans;
        ASSERT_GE(field.clearance(h.position), 0.3 - 1e-9) << path;
        ASSERT_TRUE(hiddenInScan(r.map_scan, h.position)) << path;
        const Vec2 to_h = h.position - robot.position();
        ASSERT_LT(caster.cast(robot.position(), to_h.normalized(), to_h.norm()), to_h.norm())
            << path << ": seen from (" << robot.x << ", " << robot.y << ")";
        ASSERT_GE(h.corner, 0);
        ASSERT_LT(h.corner, static_cast<int>(r.corners.size()));
      }
    }
    EXPECT_GT(humans, 100) << path;  // the check is not vacuous (the L corridor, fewest, has 169)
  }
}

}  // namespace
}  // namespace lookout::perception
