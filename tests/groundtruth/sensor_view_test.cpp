// Ray casts and the field of view on hand-made maps (groundtruth_maps.hpp).

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/groundtruth/sensor_view.hpp"
#include "groundtruth_maps.hpp"

namespace lookout::groundtruth {
namespace {

using testing::wallAhead;

TEST(CastRay, StopsAtTheFirstBlockedCellsFace) {
  const sim::OccupancyGrid grid = wallAhead();
  EXPECT_NEAR(castRay(grid, {1.0, 5.0}, 0.0, 7.0), 2.0, 1e-12);      // the wall's face x = 3
  EXPECT_NEAR(castRay(grid, {1.0, 5.0}, sim::kPi, 7.0), 1.0, 1e-12);  // the grid's edge x = 0
  // Up at 45 degrees from (1, 5): the edge y = 10 at 5 sqrt(2) = 7.07 m, past the range.
  EXPECT_DOUBLE_EQ(castRay(grid, {1.0, 5.0}, sim::kPi / 4.0, 7.0), 7.0);
  // Towards the wall's corner region at 20 degrees: meets x = 3 at y = 5 + 2 tan 20 = 5.728 (< 6): 2 / cos 20.
  EXPECT_NEAR(castRay(grid, {1.0, 5.0}, 20.0 * sim::kPi / 180.0, 7.0), 2.0 / std::cos(20.0 * sim::kPi / 180.0), 1e-9);
  EXPECT_EQ(castRay(grid, {3.1, 5.0}, 0.0, 7.0), 0.0);  // from inside the wall
}

// The wall hides the wedge between the rays through (3, 4) and (3, 6),
// +-26.57 degrees, beyond x = 3.
TEST(DiscInView, BehindTheWallHiddenBesideItSeenBehindTheRobotOutOfView) {
  const sim::OccupancyGrid grid = wallAhead();
  const SensorView view;
  const sim::Pose2 robot{1.0, 5.0, 0.0};
  // (5, 5): 4 m away, half-width asin(0.3 / 4) = 4.3 deg inside the 26.6 deg shadow.
  EXPECT_FALSE(discInView(grid, robot, view, {5.0, 5.0}, 0.3));
  // (5, 7.5): bearing atan(2.5 / 4) = 32 deg, outside the shadow.
  EXPECT_TRUE(discInView(grid, robot, view, {5.0, 7.5}, 0.3));
  // (5, 6.95): bearing 26.26 deg, its disc reaches up to 26.26 + 4.14 deg, past the shadow's edge.
  EXPECT_TRUE(discInView(grid, robot, view, {5.0, 6.95}, 0.3));
  // (-1, 5) is free space straight behind the robot: bearing 180 deg, outside the 270 deg view.
  EXPECT_FALSE(discInView(grid, robot, view, {-0.5, 5.0}, 0.3));
  // 8 m away in the open, past the 7 m range: (1, 9.5) is 4.5 m up, in range; (9.3, 5.0) is
  // hidden by the wall; (7.8, 9.5) at 8.16 m (its near edge 7.86 m) is out of range.
  EXPECT_TRUE(discInView(grid, robot, view, {1.0, 9.5}, 0.3));
  EXPECT_FALSE(discInView(grid, robot, view, {7.8, 9.5}, 0.3));
}

TEST(VisibilityPolygon, FanFromTheSensorAcrossTheFieldOfView) {
  const sim::OccupancyGrid grid = wallAhead();
  const sim::Polygon p = visibilityPolygon(grid, {1.0, 5.0, 0.0}, SensorView{}, 1.0 * sim::kPi / 180.0);
  ASSERT_EQ(p.points.size(), 1u + 271u);  // the sensor, then 271 rays from -135 to +135 deg
  EXPECT_NEAR(p.points[1 + 135].x(), 3.0, 1e-9);  // the centre ray on the wall's face
  EXPECT_TRUE(sim::pointInPolygon({2.5, 5.0}, p));   // in front of the wall
  EXPECT_FALSE(sim::pointInPolygon({4.0, 5.0}, p));  // behind it
}

}  // namespace
}  // namespace lookout::groundtruth
