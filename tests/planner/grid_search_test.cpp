// A* memory kept between searches: a search after others (an enclosed goal
// that fills the reachable cells, then a different start and goal) visits the
// same cells and returns the same path as a fresh one, and a search on a grid
// of another size reallocates its nodes; the goal field's paths by hand.

#include "lookout/planner/global/grid_search.hpp"

#include <gtest/gtest.h>

#include "planner_test_maps.hpp"

namespace lookout::planner {
namespace {

using testing::freeGrid;
using testing::occupy;

constexpr double kSqrt2 = 1.41421356237309504880;

// Radius 0.1 m on a 0.1 m grid: one cell of inflation round every obstacle
// and the edge (see global_planner_test.cpp), no wall cost.
InflatedGrid inflated(const sim::DistanceField& field) {
  InflationConfig config;
  config.robot_radius = 0.1;
  config.cost_weight = 0.0;
  return InflatedGrid(field, config);
}

void expectSame(const GridSearchResult& a, const GridSearchResult& b) {
  EXPECT_EQ(a.found, b.found);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.cost, b.cost);  // bit for bit: the same order of additions
  EXPECT_EQ(a.expanded, b.expanded);
}

TEST(GridSearchTest, ReusedMemoryGivesTheSameResultsAsAFreshSearch) {
  // 30 x 30 cells, a wall on row 15 with a gap at columns 5..9 (as in
  // GlobalPlannerTest.WallWithOneGapForcesTheHandComputedDetour), and a box
  // of walls round cell (25, 25) that makes it unreachable.
  sim::OccupancyGrid grid = freeGrid(30, 30, 0.1);
  occupy(grid, 0, 15, 4, 15);
  occupy(grid, 10, 15, 29, 15);
  occupy(grid, 22, 22, 28, 22);
  occupy(grid, 22, 28, 28, 28);
  occupy(grid, 22, 22, 22, 28);
  occupy(grid, 28, 22, 28, 28);
  const sim::DistanceField field(grid);
  const InflatedGrid cells = inflated(field);
  const int start = cells.index(20, 5);
  const int goal = cells.index(20, 19);
  const int enclosed = cells.index(25, 25);
  const int other_start = cells.index(3, 3);

  GridSearch reused;
  const GridSearchResult first = reused.search(cells, start, goal);
  const GridSearchResult none = reused.search(cells, start, enclosed);
  const GridSearchResult second = reused.search(cells, other_start, goal);
  const GridSearchResult again = reused.search(cells, start, goal);

  // The detour through the gap: (20, 5) -> (8, 13) is 8 diagonals and 4
  // straights, (8, 13) -> (8, 17) 4 straights, (8, 17) -> (20, 19) 2
  // diagonals and 10 straights: (10 sqrt2 + 18) * 0.1 m.
  ASSERT_TRUE(first.found);
  EXPECT_NEAR(first.cost, (10 * kSqrt2 + 18) * 0.1, 1e-9);
  EXPECT_EQ(first.cells.front(), start);
  EXPECT_EQ(first.cells.back(), goal);
  EXPECT_FALSE(none.found);
  EXPECT_GT(none.expanded, first.expanded);  // it searched every reachable cell
  expectSame(first, searchGrid(cells, start, goal));
  expectSame(none, searchGrid(cells, start, enclosed));
  expectSame(second, searchGrid(cells, other_start, goal));
  expectSame(again, first);
}

TEST(GridSearchTest, AGridOfAnotherSizeGetsItsOwnNodes) {
  // 10 x 10 then 20 x 5 cells, both open: straight runs along a row of
  // 5 and 12 cells cost 0.5 m and 1.2 m.
  const sim::DistanceField square_field(freeGrid(10, 10, 0.1));
  const sim::DistanceField wide_field(freeGrid(20, 5, 0.1));
  const InflatedGrid square = inflated(square_field);
  const InflatedGrid wide = inflated(wide_field);
  GridSearch search;
  const GridSearchResult a = search.search(square, square.index(2, 4), square.index(7, 4));
  const GridSearchResult b = search.search(wide, wide.index(3, 2), wide.index(15, 2));
  ASSERT_TRUE(a.found);
  ASSERT_TRUE(b.found);
  EXPECT_NEAR(a.cost, 0.5, 1e-12);
  EXPECT_NEAR(b.cost, 1.2, 1e-12);
  EXPECT_EQ(b.cells.size(), 13u);
}

TEST(GridSearchTest, TheFieldGivesEachCellItsPathDownToTheSource) {
  // 10 x 10 open cells, source (2, 2). From (7, 4): 2 diagonals and 3
  // straights, (2 sqrt2 + 3) * 0.1 m, 6 cells; from (2, 7): 5 straights down
  // column 2. A border cell (0, 5) is not traversable: not reached. A
  // reached cell's path is A*'s cost from it (the step cost is symmetric).
  const sim::DistanceField field(freeGrid(10, 10, 0.1));
  const InflatedGrid cells = inflated(field);
  GridSearch none;
  EXPECT_FALSE(none.pathTo(cells.index(7, 4)).found);  // nothing searched yet

  GridSearch search;
  const int source = cells.index(2, 2);
  EXPECT_EQ(search.searchAll(cells, source), 64);  // the 8 x 8 inner cells
  const GridSearchResult far = search.pathTo(cells.index(7, 4));
  ASSERT_TRUE(far.found);
  EXPECT_NEAR(far.cost, (2 * kSqrt2 + 3) * 0.1, 1e-12);
  ASSERT_EQ(far.cells.size(), 6u);
  EXPECT_EQ(far.cells.front(), cells.index(7, 4));
  EXPECT_EQ(far.cells.back(), source);
  const GridSearchResult up = search.pathTo(cells.index(2, 7));
  ASSERT_TRUE(up.found);
  EXPECT_NEAR(up.cost, 0.5, 1e-12);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(up.cells[static_cast<std::size_t>(k)], cells.index(2, 7 - k));
  EXPECT_FALSE(search.pathTo(cells.index(0, 5)).found);
  EXPECT_EQ(search.pathTo(source).cells, std::vector<int>{source});
  EXPECT_EQ(search.pathTo(source).cost, 0.0);
  EXPECT_NEAR(far.cost, searchGrid(cells, cells.index(7, 4), source).cost, 1e-12);
}

}  // namespace
}  // namespace lookout::planner
