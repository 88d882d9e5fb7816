// The neighbour grid against what it stands for: every point within the
// radius, in index order, whatever the cell size.

#include "lookout/agents/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lookout::agents {
namespace {

std::vector<int> bruteForce(const std::vector<Vec2>& points, const Vec2& p, double radius) {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if ((points[static_cast<std::size_t>(i)] - p).squaredNorm() <= radius * radius) out.push_back(i);
  }
  return out;
}

// By hand: the points (0,0), (3,0), (0,4), (3,4), (10,10). From (0,0) with
// radius 5: (0,0) at 0, (3,0) at 3, (0,4) at 4, (3,4) at exactly 5 (kept:
// distance <= radius), (10,10) at 14.1 (not). From (10,10) with radius 1:
// only itself.
TEST(NeighbourGrid, FindsThePointsWithinTheRadiusInIndexOrder) {
  const std::vector<Vec2> points{{10.0, 10.0}, {3.0, 4.0}, {0.0, 0.0}, {0.0, 4.0}, {3.0, 0.0}};
  for (const double cell : {0.5, 1.25, 5.0, 20.0}) {
    NeighbourGrid grid;
    grid.build(points, cell);
    std::vector<int> out;
    grid.within({0.0, 0.0}, 5.0, out);
    EXPECT_EQ(out, (std::vector<int>{1, 2, 3, 4})) << "cell " << cell;
    grid.within({10.0, 10.0}, 1.0, out);
    EXPECT_EQ(out, (std::vector<int>{0})) << "cell " << cell;
  }
}

// A dense lattice, many queries inside and outside its box, radii around
// the cell sizes: the same answer as the loop over all points. Points on
// the circle itself (lattice spacing 0.5, radius 2.5 from a lattice point:
// (1.5, 2), (2.5, 0), ...) must be kept, whichever cell holds them.
TEST(NeighbourGrid, AgreesWithTheLoopOverAllPoints) {
  std::vector<Vec2> points;
  for (int i = 0; i < 30; ++i) {
    for (int k = 0; k < 20; ++k) points.emplace_back(0.5 * i + 0.01 * (k % 3), 0.5 * k);
  }
  for (const double cell : {0.3, 1.25, 2.5, 5.0}) {
    NeighbourGrid grid;
    grid.build(points, cell);
    std::vector<int> out;
    for (int q = 0; q < 200; ++q) {
      const Vec2 p(-2.0 + 0.097 * q, -1.0 + std::fmod(0.37 * q, 12.0));
      for (const double radius : {0.0, 0.7, 2.5, 5.0}) {
        grid.within(p, radius, out);
        ASSERT_EQ(out, bruteForce(points, p, radius)) << "cell " << cell << " query " << q << " radius " << radius;
      }
    }
    grid.within({1.0, 1.0}, 2.5, out);  // a lattice point: its ring at 2.5 m
    EXPECT_EQ(out, bruteForce(points, {1.0, 1.0}, 2.5));
  }
}

// A query reads, in each row of cells, only the x-range its disc spans at
// that row. The twelve lattice points exactly 5 m from (0, 0), (+-3, +-4),
// (+-4, +-3), (+-5, 0), (0, +-5), lie on the rows' edges for cells of 1 m
// and 1.25 m (the box starts at -5): each is kept, and (4, 4), 5.66 m away,
// and (1, 5), 5.10 m, are not. From (0.001, 0) only the five right of x = 0
// stay within 5 m ((3, +-4) at 4.9994 m, (4, +-3), (5, 0) at 4.999 m); those
// left of it and (0, +-5), at 5.0000001 m, are just outside.
TEST(NeighbourGrid, KeepsThePointsOnTheCircleInEveryRow) {
  const std::vector<Vec2> points{{3, 4},  {-3, 4}, {3, -4},  {-3, -4}, {4, 3},  {-4, 3}, {4, -3},
                                 {-4, -3}, {5, 0},  {-5, 0}, {0, 5},   {0, -5}, {4, 4},  {1, 5}};
  for (const double cell : {1.0, 1.25, 2.5}) {
    NeighbourGrid grid;
    grid.build(points, cell);
    std::vector<int> out;
    grid.within({0.0, 0.0}, 5.0, out);
    EXPECT_EQ(out, (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11})) << "cell " << cell;
    grid.within({0.001, 0.0}, 5.0, out);
    EXPECT_EQ(out, (std::vector<int>{0, 2, 4, 6, 8})) << "cell " << cell;
  }
}

}  // namespace
}  // namespace lookout::agents
