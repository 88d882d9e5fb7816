// Each cell's candidate squares (DistanceField::squareCandidates) on a grid
// counted on paper, and the cache that keeps them against the field's own
// look-up, bit for bit, on random grids.

#include "lookout/sim/nearest_square_cache.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lookout/sim/rng.hpp"

namespace lookout::sim {
namespace {

// A 10 x 10 grid whose bottom row is wall.
OccupancyGrid floorGrid() {
  OccupancyGrid grid(10, 10, 0.1, Vec2(0.0, 0.0));
  for (int x = 0; x < 10; ++x) grid.set(x, 0, Cell::Occupied);
  return grid;
}

TEST(SquareCandidates, AboveAFloorTheSquaresWithinTheFarthestCornersReach) {
  // Cell (5, 3) spans [5, 6] x [3, 4] (cell units). The 3 x 3 cells around
  // it store (4, 0), (5, 0), (6, 0) as their nearest obstacles. Farthest
  // corner to square (5, 0) = [5, 6] x [0, 1]: (5, 4) or (6, 4), gap (0, 3),
  // so B^2 = 9 (squares (4, 0) and (6, 0) give 1 + 9 = 10). Square (x, 0)
  // is at least (|x - 5| - 1)^2 + 2^2 from the cell: 4 for x = 4..6, 5 for
  // 3 and 7, 8 for 2 and 8, 13 for 1 and 9 (out, above 9). The scan ends at
  // offset 5, where the column gap alone is 16 > 9. In the order
  // nearestSquare considers them (3 x 3 first, then columns 5, 6, 4, 7, 3,
  // ...), seen ones once:
  const DistanceField field(floorGrid());
  std::vector<CellIndex> out;
  field.squareCandidates({5, 3}, out);
  const std::vector<CellIndex> expected = {{4, 0}, {5, 0}, {6, 0}, {7, 0}, {3, 0}, {8, 0}, {2, 0}};
  EXPECT_EQ(out, expected);
}

TEST(SquareCandidates, NoneOutsideTheGridOrWithoutObstacles) {
  const DistanceField field(floorGrid());
  std::vector<CellIndex> out{{1, 1}};
  field.squareCandidates({-1, 3}, out);
  EXPECT_TRUE(out.empty());
  const DistanceField empty(OccupancyGrid(5, 5, 0.1, Vec2(0.0, 0.0)));
  empty.squareCandidates({2, 2}, out);
  EXPECT_TRUE(out.empty());
  NearestSquareCache cache(&empty);
  EXPECT_FALSE(cache.nearestSquare(Vec2(0.25, 0.25)).found);
}

TEST(NearestSquareCache, TheFieldsAnswerAboveAFloor) {
  // The point (0.55, 0.37) m is (5.5, 3.7) cells: 2.7 cells above the
  // floor's top face (y = 1), so 0.27 m, at (0.55, 0.1).
  const DistanceField field(floorGrid());
  NearestSquareCache cache(&field);
  const DistanceField::SquareHit hit = cache.nearestSquare(Vec2(0.55, 0.37));
  ASSERT_TRUE(hit.found);
  EXPECT_NEAR(hit.distance, 0.27, 1e-12);
  EXPECT_NEAR(hit.closest.x(), 0.55, 1e-12);
  EXPECT_NEAR(hit.closest.y(), 0.1, 1e-12);
  EXPECT_EQ(cache.cellsKept(), 1);
  cache.nearestSquare(Vec2(0.51, 0.31));  // the same cell
  EXPECT_EQ(cache.cellsKept(), 1);
  EXPECT_FALSE(cache.nearestSquare(Vec2(-0.05, 0.3)).found);  // off the grid, as the field
}

OccupancyGrid randomGrid(Rng& rng) {
  const int w = 1 + static_cast<int>(rng.below(40));
  const int h = 1 + static_cast<int>(rng.below(40));
  const double density = rng.uniform(0.0, 0.25);
  OccupancyGrid grid(w, h, 0.05, Vec2(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)));
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      if (rng.uniform() < density) grid.set(cx, cy, Cell::Occupied);
    }
  }
  return grid;
}

TEST(NearestSquareCache, EqualsTheFieldBitForBitOnRandomGrids) {
  // Random points, points on cell corners and faces (where squares tie), and
  // the same cells again and again (the kept candidates). A candidate list
  // missing a square that can win would fail here: dropping the final
  // filter's equality case (<= to <) made it fail.
  Rng rng(2026);
  for (int g = 0; g < 150; ++g) {
    const DistanceField field(randomGrid(rng));
    const OccupancyGrid& grid = field.grid();
    NearestSquareCache cache(&field);
    for (int i = 0; i < 400; ++i) {
      Vec2 u(rng.uniform(-1.0, grid.width() + 1.0), rng.uniform(-1.0, grid.height() + 1.0));
      if (i % 4 == 1) u = Vec2(std::round(u.x()), u.y());
      if (i % 4 == 2) u = Vec2(std::round(u.x()), std::round(u.y()));
      const Vec2 p = grid.origin() + grid.resolution() * u;
      const DistanceField::SquareHit want = field.nearestSquare(p);
      const DistanceField::SquareHit got = cache.nearestSquare(p);
      ASSERT_EQ(got.found, want.found) << "grid " << g << " point " << i;
      ASSERT_EQ(got.distance, want.distance) << "grid " << g << " point " << i;
      ASSERT_EQ(got.closest.x(), want.closest.x()) << "grid " << g << " point " << i;
      ASSERT_EQ(got.closest.y(), want.closest.y()) << "grid " << g << " point " << i;
    }
  }
}

TEST(ClearanceAtLeast, AnswersAsTheExactClearanceOnRandomGrids) {
  // Thresholds at the exact clearance, a hair either side of it, and a
  // spread below and above: the constant-time bound must never say yes
  // where the exact test says no. Claiming the bound without the diagonal
  // (the centre distance alone) fails here.
  Rng rng(77);
  for (int g = 0; g < 150; ++g) {
    const DistanceField field(randomGrid(rng));
    const OccupancyGrid& grid = field.grid();
    for (int i = 0; i < 300; ++i) {
      const Vec2 u(rng.uniform(-1.0, grid.width() + 1.0), rng.uniform(-1.0, grid.height() + 1.0));
      const Vec2 p = grid.origin() + grid.resolution() * u;
      const double exact = field.clearance(p);
      const double finite = std::isfinite(exact) ? exact : 10.0;
      for (double c : {exact, std::nextafter(finite, 0.0), std::nextafter(finite, 100.0), 0.5 * finite,
                       rng.uniform(0.0, 1.0), rng.uniform(-0.1, 0.3)}) {
        ASSERT_EQ(field.clearanceAtLeast(p, c), exact >= c) << "grid " << g << " point " << i << " c " << c;
      }
    }
  }
}

TEST(NearestSquareCache, RebindingForgetsTheCells) {
  const DistanceField a(floorGrid());
  OccupancyGrid wall_left(10, 10, 0.1, Vec2(0.0, 0.0));
  for (int y = 0; y < 10; ++y) wall_left.set(0, y, Cell::Occupied);
  const DistanceField b(wall_left);
  NearestSquareCache cache(&a);
  EXPECT_NEAR(cache.nearestSquare(Vec2(0.55, 0.37)).distance, 0.27, 1e-12);  // above the floor
  cache.rebind(&b);
  EXPECT_EQ(cache.cellsKept(), 0);
  EXPECT_NEAR(cache.nearestSquare(Vec2(0.55, 0.37)).distance, 0.45, 1e-12);  // right of the wall x = 0.1
}

}  // namespace
}  // namespace lookout::sim
