// The distance field against brute force on random grids, and on hand-drawn
// grids whose distances can be counted on paper.

#include "lookout/sim/distance_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lookout/sim/rng.hpp"

namespace lookout::sim {
namespace {

OccupancyGrid randomGrid(Rng& rng, double resolution, const Vec2& origin) {
  const int w = 1 + static_cast<int>(rng.below(40));
  const int h = 1 + static_cast<int>(rng.below(40));
  const double density = rng.uniform(0.0, 0.3);
  OccupancyGrid grid(w, h, resolution, origin);
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      const double u = rng.uniform();
      if (u < density) grid.set(cx, cy, u < density / 2 ? Cell::Occupied : Cell::Unknown);
    }
  }
  return grid;
}

double bruteCellDistance(const OccupancyGrid& grid, int cx, int cy) {
  double best = std::numeric_limits<double>::infinity();
  for (int oy = 0; oy < grid.height(); ++oy)
    for (int ox = 0; ox < grid.width(); ++ox)
      if (grid.at(ox, oy) != Cell::Free) best = std::min(best, std::hypot(double(ox - cx), double(oy - cy)));
  return best * grid.resolution();
}

// Distance from p to the union of the obstacle squares, by trying every one.
double bruteClearance(const OccupancyGrid& grid, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  const double r = grid.resolution();
  for (int oy = 0; oy < grid.height(); ++oy) {
    for (int ox = 0; ox < grid.width(); ++ox) {
      if (grid.at(ox, oy) == Cell::Free) continue;
      const Vec2 lo = grid.origin() + r * Vec2(ox, oy);
      const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - (lo.x() + r)});
      const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - (lo.y() + r)});
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

TEST(DistanceFieldTest, CellDistanceEqualsBruteForceOnRandomGrids) {
  Rng rng(12345);
  for (int trial = 0; trial < 200; ++trial) {
    const OccupancyGrid grid = randomGrid(rng, 0.05, Vec2(-1.0, 2.0));
    const DistanceField field(grid);
    for (int cy = 0; cy < grid.height(); ++cy) {
      for (int cx = 0; cx < grid.width(); ++cx) {
        const double expected = bruteCellDistance(grid, cx, cy);
        if (std::isinf(expected)) {
          EXPECT_TRUE(std::isinf(field.cellDistance(cx, cy)));
        } else {
          ASSERT_NEAR(field.cellDistance(cx, cy), expected, 1e-12) << "trial " << trial << " cell " << cx << "," << cy;
        }
      }
    }
  }
}

TEST(DistanceFieldTest, ClearanceEqualsBruteForceAtRandomPoints) {
  Rng rng(777);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const OccupancyGrid grid = randomGrid(rng, 0.1, Vec2(0.3, -0.7));
    const DistanceField field(grid);
    for (int k = 0; k < 200; ++k) {
      const Vec2 p = grid.origin() + Vec2(rng.uniform(0.0, grid.widthMeters()), rng.uniform(0.0, grid.heightMeters()));
      const CellIndex c = grid.cellOf(p);
      if (!grid.inBounds(c.x(), c.y())) continue;
      const double expected = grid.at(c.x(), c.y()) == Cell::Free ? bruteClearance(grid, p) : 0.0;
      const double got = field.clearance(p);
      if (std::isinf(expected)) {
        EXPECT_TRUE(std::isinf(got));
      } else {
        ASSERT_NEAR(got, expected, 1e-9) << "trial " << trial << " point " << p.transpose();
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 10000);
}

// One obstacle at cell (2, 2) of a 5x5 grid, resolution 0.5 m:
//   cell (3, 2): 1 cell = 0.5 m; (3, 3): sqrt(2) cells = 0.7071 m;
//   (4, 2): 2 cells = 1 m; (4, 4): 2 sqrt(2) = 1.4142 m; (0, 1): sqrt(5) = 1.1180 m.
TEST(DistanceFieldTest, SingleObstacleCellDistances) {
  OccupancyGrid grid(5, 5, 0.5, Vec2(10.0, 20.0));
  grid.set(2, 2, Cell::Occupied);
  const DistanceField field(grid);
  EXPECT_DOUBLE_EQ(field.cellDistance(2, 2), 0.0);
  EXPECT_DOUBLE_EQ(field.cellDistance(3, 2), 0.5);
  EXPECT_DOUBLE_EQ(field.cellDistance(3, 3), 0.5 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(field.cellDistance(4, 2), 1.0);
  EXPECT_DOUBLE_EQ(field.cellDistance(4, 4), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(field.cellDistance(0, 1), 0.5 * std::sqrt(5.0));
  EXPECT_EQ(field.nearestObstacle(0, 4), CellIndex(2, 2));
  EXPECT_DOUBLE_EQ(field.cellDistance(-1, 0), 0.0);  // outside the grid
}

// The obstacle square spans x in [11, 11.5], y in [21, 21.5].
//   p = (12.25, 21.25): straight right of it, 0.75 m from its right face,
//   pointing away along +x.
//   p = (11.9, 21.8): beyond the corner (11.5, 21.5): hypot(0.4, 0.3) = 0.5,
//   away direction (0.8, 0.6).
TEST(DistanceFieldTest, ClearanceIsToTheObstacleSquare) {
  OccupancyGrid grid(5, 5, 0.5, Vec2(10.0, 20.0));
  grid.set(2, 2, Cell::Occupied);
  const DistanceField field(grid);
  EXPECT_NEAR(field.clearance(Vec2(12.25, 21.25)), 0.75, 1e-12);
  EXPECT_NEAR(field.clearance(Vec2(11.9, 21.8)), 0.5, 1e-12);
  const Vec2 away = field.awayFromObstacle(Vec2(11.9, 21.8));
  EXPECT_NEAR(away.x(), 0.8, 1e-12);
  EXPECT_NEAR(away.y(), 0.6, 1e-12);
  EXPECT_NEAR(field.awayFromObstacle(Vec2(12.25, 21.25)).x(), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(field.clearance(Vec2(11.2, 21.2)), 0.0);  // inside the obstacle
  EXPECT_EQ(field.awayFromObstacle(Vec2(11.2, 21.2)), Vec2::Zero());
  EXPECT_DOUBLE_EQ(field.clearance(Vec2(9.0, 21.0)), 0.0);  // outside the grid
}

TEST(DistanceFieldTest, UnknownCellsAreObstacles) {
  // Unknown at (0, 0) of a 3x1 grid: cell (2, 0) is 2 cells = 2 m away.
  OccupancyGrid grid(3, 1, 1.0, Vec2::Zero());
  grid.set(0, 0, Cell::Unknown);
  EXPECT_DOUBLE_EQ(DistanceField(grid).cellDistance(2, 0), 2.0);
}

TEST(DistanceFieldTest, NoObstacleGivesInfinity) {
  const OccupancyGrid grid(4, 3, 0.1, Vec2::Zero());
  const DistanceField field(grid);
  EXPECT_TRUE(std::isinf(field.cellDistance(1, 1)));
  EXPECT_TRUE(std::isinf(field.clearance(Vec2(0.15, 0.15))));
  EXPECT_EQ(field.nearestObstacle(1, 1), CellIndex(-1, -1));
  EXPECT_EQ(field.awayFromObstacle(Vec2(0.15, 0.15)), Vec2::Zero());
}

}  // namespace
}  // namespace lookout::sim
