// A human sent straight at a wall stops short of it, near the balance point
// of its driving term and the wall's repulsion, and never gets its centre
// nearer the wall than its radius (less the 2 cm guard).

#include <gtest/gtest.h>

#include <cmath>

#include "agents_fixture.hpp"
#include "lookout/sim/walls.hpp"

namespace lookout::agents {
namespace {

using testing::SmallWorld;

// Standing against the wall, v = 0, the driving term v0 / tau = 1.3 / 0.5 =
// 2.6 m/s^2 balances the wall's A exp((r - c) / B) = 25 exp((0.3 - c) / 0.08)
// at c = 0.3 - 0.08 ln(2.6 / 25) = 0.3 + 0.08 * 2.2634 = 0.4811 m.
const double kBalance = 0.3 - 0.08 * std::log(2.6 / 25.0);

TEST(WallApproach, StopsShortOfAGridWallNearTheBalancePoint) {
  // A 12 x 4 m grid at 5 cm with a wall over the full height at x in [8, 8.2].
  // The human walks from (2, 2) towards (10, 2), behind the wall.
  sim::OccupancyGrid grid = testing::freeGrid(12.0, 4.0, 0.05, {0.0, 0.0});
  testing::fillBox(grid, {8.0, 0.0}, {8.2, 4.0});
  SmallWorld w(grid);
  Crowd crowd({testing::walker({2.0, 2.0}, {{10.0, 2.0}})}, w.world, w.field);
  double max_x = 0.0;
  for (int k = 0; k < 1500; ++k) {
    step(w, crowd, testing::robotAt({-50.0, -50.0}));
    ASSERT_TRUE(testing::clearOfWalls(w, crowd)) << "step " << k;
    max_x = std::max(max_x, crowd.states()[0].position.x());
  }
  // The wall's face is at x = 8 (the first occupied column's left edge).
  const HumanState& s = crowd.states()[0];
  EXPECT_LT(max_x, 8.0 - 0.3);  // never touching the face
  EXPECT_NEAR(s.position.x(), 8.0 - kBalance, 0.01);  // x = 7.519: near, not stuck far off
  EXPECT_NEAR(s.position.y(), 2.0, 0.01);
  EXPECT_LT(s.velocity.norm(), 0.02);
  EXPECT_FALSE(s.finished);
  EXPECT_EQ(w.world.contacts().human_wall, 0);
}

TEST(WallApproach, StopsShortOfAnExactPolygonWallAtAnAngle) {
  // A thick segment wall from (6, 0) to (8, 6), 0.2 m thick, as an exact Box2D
  // polygon; the field is its rasterization at 5 cm (cells overlapping the wall,
  // so the field's wall is at most one cell fatter). The human walks from
  // (2, 3) to (12, 3), meeting the wall at an angle: it slides along it or
  // stands off it, but its centre keeps clear of it.
  sim::Walls walls;
  walls.segments.push_back({{6.0, 0.0}, {8.0, 6.0}, 0.2});
  const std::vector<sim::Polygon> polygons = sim::wallPolygons(walls);
  SmallWorld w(sim::gridForWalls(polygons, 0.05, 6.0), polygons);
  Crowd crowd({testing::walker({2.0, 3.0}, {{12.0, 3.0}})}, w.world, w.field);
  const sim::Segment centre_line{{6.0, 0.0}, {8.0, 6.0}};
  double nearest = INFINITY;
  for (int k = 0; k < 1500; ++k) {
    step(w, crowd, testing::robotAt({-50.0, -50.0}));
    ASSERT_TRUE(testing::clearOfWalls(w, crowd)) << "step " << k;
    nearest = std::min(nearest, sim::distanceToSegment(crowd.states()[0].position, centre_line));
  }
  // Exact distance from the wall's centre line: radius + half thickness = 0.4 m
  // would be touching; it stays off by the wall force.
  EXPECT_GT(nearest, 0.4 + 0.05);
  // It got near, though: within the balance distance plus a cell or so of
  // rasterization (0.48 + 0.1 + 0.07).
  EXPECT_LT(nearest, 0.1 + kBalance + 0.07);
  EXPECT_EQ(w.world.contacts().human_wall, 0);
}

}  // namespace
}  // namespace lookout::agents
