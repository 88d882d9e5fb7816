// Scenario walls: their polygons, and which cells they mark on the grid.

#include "lookout/sim/walls.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "lookout/sim/rng.hpp"

namespace lookout::sim {
namespace {

std::set<std::pair<int, int>> occupiedCells(const OccupancyGrid& grid) {
  std::set<std::pair<int, int>> cells;
  for (int cy = 0; cy < grid.height(); ++cy)
    for (int cx = 0; cx < grid.width(); ++cx)
      if (grid.at(cx, cy) == Cell::Occupied) cells.insert({cx, cy});
  return cells;
}

TEST(WallsTest, SegmentBecomesACounterClockwiseRectangle) {
  // (0,0)-(2,0), thickness 0.2: the rectangle [0, 2] x [-0.1, 0.1], area 0.4.
  Walls walls;
  walls.segments.push_back({Vec2(0, 0), Vec2(2, 0), 0.2});
  const auto polygons = wallPolygons(walls);
  ASSERT_EQ(polygons.size(), 1u);
  ASSERT_EQ(polygons[0].points.size(), 4u);
  EXPECT_NEAR(signedArea(polygons[0]), 0.4, 1e-12);
  EXPECT_TRUE(polygons[0].points[0].isApprox(Vec2(0, -0.1)));
  EXPECT_TRUE(polygons[0].points[2].isApprox(Vec2(2, 0.1)));
}

TEST(WallsTest, BoxIsRotatedAboutItsCentre) {
  // Centre (1, 1), size 2 x 1, yaw 90 deg: x in [0.5, 1.5], y in [0, 2], area 2.
  Walls walls;
  walls.boxes.push_back({Vec2(1, 1), Vec2(2, 1), kPi / 2});
  const Polygon box = wallPolygons(walls)[0];
  EXPECT_NEAR(signedArea(box), 2.0, 1e-12);
  for (const Vec2& p : box.points) {
    EXPECT_NEAR(std::abs(p.x() - 1.0), 0.5, 1e-12);
    EXPECT_NEAR(std::abs(p.y() - 1.0), 1.0, 1e-12);
  }
}

TEST(WallsTest, ClockwisePolygonIsReversed) {
  Walls walls;
  walls.polygons.push_back({{Vec2(0, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, 0)}});  // clockwise
  EXPECT_NEAR(signedArea(wallPolygons(walls)[0]), 1.0, 1e-12);
}

// Box x in [0.3, 0.6], y in [0.25, 0.45] on a 0.1 m grid from (0, 0):
// cells cx 3..5 (the box ends on the line x = 0.6, so cell 6 only touches),
// cy 2..4 (y 0.25 and 0.45 fall inside rows 2 and 4): 9 cells.
TEST(WallsTest, BoxMarksExactlyTheCellsItOverlaps) {
  OccupancyGrid grid(10, 10, 0.1, Vec2::Zero());
  Walls walls;
  walls.boxes.push_back({Vec2(0.45, 0.35), Vec2(0.3, 0.2), 0.0});
  rasterizeWalls(wallPolygons(walls), grid);
  std::set<std::pair<int, int>> expected;
  for (int cx = 3; cx <= 5; ++cx)
    for (int cy = 2; cy <= 4; ++cy) expected.insert({cx, cy});
  EXPECT_EQ(occupiedCells(grid), expected);
}

// A square of side 0.2 turned 45 deg about (0.5, 0.5): the diamond
// |x - 0.5| + |y - 0.5| <= 0.1414. It reaches cells whose nearest point to
// (0.5, 0.5) is within 0.1414 in that norm: the 4 around the centre (0) and
// the 8 next to them along the axes (0.1); the diagonal ones (0.2) are out.
TEST(WallsTest, RotatedBoxMarksAPlus) {
  OccupancyGrid grid(10, 10, 0.1, Vec2::Zero());
  Walls walls;
  walls.boxes.push_back({Vec2(0.5, 0.5), Vec2(0.2, 0.2), kPi / 4});
  rasterizeWalls(wallPolygons(walls), grid);
  const std::set<std::pair<int, int>> expected = {
      {4, 4}, {5, 4}, {4, 5}, {5, 5},                  // around the centre
      {3, 4}, {3, 5}, {6, 4}, {6, 5},                  // left and right
      {4, 3}, {5, 3}, {4, 6}, {5, 6}};                 // below and above
  EXPECT_EQ(occupiedCells(grid), expected);
}

// The L (0,0) (0.3,0) (0.3,0.1) (0.1,0.1) (0.1,0.3) (0,0.3) covers cells
// (0,0) (1,0) (2,0) (0,1) (0,2); the notch cell (1,1) only touches a corner.
TEST(WallsTest, ConcavePolygonLeavesItsNotchFree) {
  OccupancyGrid grid(5, 5, 0.1, Vec2::Zero());
  rasterizeWalls({{{Vec2(0, 0), Vec2(0.3, 0), Vec2(0.3, 0.1), Vec2(0.1, 0.1), Vec2(0.1, 0.3), Vec2(0, 0.3)}}}, grid);
  const std::set<std::pair<int, int>> expected = {{0, 0}, {1, 0}, {2, 0}, {0, 1}, {0, 2}};
  EXPECT_EQ(occupiedCells(grid), expected);
}

// A wall 1 cm thick on 10 cm cells, at random angles across the grid. Every
// free cell lies wholly on one side of it, so no two 8-adjacent free cells may
// be on opposite sides: a leak through a diagonal would show as such a pair.
TEST(WallsTest, ThinDiagonalWallHasNoDiagonalGap) {
  Rng rng(4);
  for (int trial = 0; trial < 200; ++trial) {
    OccupancyGrid grid(20, 20, 0.1, Vec2::Zero());
    const Vec2 centre(rng.uniform(0.5, 1.5), rng.uniform(0.5, 1.5));
    const double angle = rng.uniform(0.0, kPi);
    const Vec2 dir(std::cos(angle), std::sin(angle));
    const Vec2 a = centre - 5.0 * dir;
    const Vec2 b = centre + 5.0 * dir;
    Walls walls;
    walls.segments.push_back({a, b, 0.01});
    rasterizeWalls(wallPolygons(walls), grid);
    auto side = [&](int cx, int cy) { return cross(a, b, grid.cellCenter(cx, cy)) > 0.0; };
    int marked = 0;
    for (int cy = 0; cy < 20; ++cy) {
      for (int cx = 0; cx < 20; ++cx) {
        if (grid.at(cx, cy) != Cell::Free) {
          ++marked;
          continue;
        }
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = cx + dx, ny = cy + dy;
            if (!grid.inBounds(nx, ny) || grid.at(nx, ny) != Cell::Free) continue;
            ASSERT_EQ(side(cx, cy), side(nx, ny)) << "trial " << trial << " leak between (" << cx << "," << cy
                                                  << ") and (" << nx << "," << ny << ")";
          }
        }
      }
    }
    EXPECT_GE(marked, 20) << "a line across a 20-cell grid crosses at least 20 cells";
  }
}

// A 1 cm wall along y = x passes exactly through cell corners, the worst case
// for a diagonal leak: at each corner (k, k) its band covers all four cells
// around it, so exactly the cells with |cx - cy| <= 1 are marked:
// 20 + 19 + 19 = 58 on a 20x20 grid (cells with |cx - cy| = 2 are 0.707 cells away).
TEST(WallsTest, ThinWallThroughCellCornersMarksBothNeighbours) {
  OccupancyGrid grid(20, 20, 0.1, Vec2::Zero());
  Walls walls;
  walls.segments.push_back({Vec2(-1, -1), Vec2(3, 3), 0.01});
  rasterizeWalls(wallPolygons(walls), grid);
  const auto cells = occupiedCells(grid);
  EXPECT_EQ(cells.size(), 58u);
  for (const auto& [cx, cy] : cells) EXPECT_LE(std::abs(cx - cy), 1);
}

// A square x, y in [0.03, 0.97], margin 0.5, resolution 0.1: the grid starts
// at floor(-0.47 / 0.1) * 0.1 = -0.5 and spans ceil((1.47 + 0.5) / 0.1) = 20
// cells; the wall covers cells 5..14 on each axis, 100 cells.
TEST(WallsTest, GridForWallsCoversThemWithMargin) {
  const Polygon square{{Vec2(0.03, 0.03), Vec2(0.97, 0.03), Vec2(0.97, 0.97), Vec2(0.03, 0.97)}};
  const OccupancyGrid grid = gridForWalls({square}, 0.1, 0.5);
  EXPECT_TRUE(grid.origin().isApprox(Vec2(-0.5, -0.5)));
  EXPECT_EQ(grid.width(), 20);
  EXPECT_EQ(grid.height(), 20);
  const auto cells = occupiedCells(grid);
  EXPECT_EQ(cells.size(), 100u);
  EXPECT_EQ(cells.count({5, 5}), 1u);
  EXPECT_EQ(cells.count({14, 14}), 1u);
  EXPECT_EQ(cells.count({4, 5}), 0u);
}

}  // namespace
}  // namespace lookout::sim
