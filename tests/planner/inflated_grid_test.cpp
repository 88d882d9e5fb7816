// The inflated grid's traversability threshold and wall cost, on a 10 x 10
// grid of 0.1 m cells (1 m square) with one obstacle cell at (5, 5), the square
// [0.5, 0.6] x [0.5, 0.6].

#include "lookout/planner/global/inflated_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner_test_maps.hpp"
#include "lookout/sim/programmer_error.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::planner {
namespace {

sim::OccupancyGrid oneObstacle() {
  sim::OccupancyGrid grid = testing::freeGrid(10, 10, 0.1);
  grid.set(5, 5, sim::Cell::Occupied);
  return grid;
}

TEST(InflatedGridTest, ThresholdIsTheRadiusWithTheDiagonalMargin) {
  // Radius 0.1: safe clearance sqrt(0.1^2 + 0.1^2 / 2) = 0.12247 m.
  const sim::DistanceField field(oneObstacle());
  const InflatedGrid grid(field, {0.1, 1.0, 2.0});
  EXPECT_NEAR(grid.safeClearance(), std::sqrt(0.015), 1e-12);
  EXPECT_FALSE(grid.traversable(5, 5));  // the obstacle
  EXPECT_FALSE(grid.traversable(5, 6));  // centre (0.55, 0.65): 0.05 m off
  EXPECT_FALSE(grid.traversable(6, 6));  // centre (0.65, 0.65): 0.0707 m off
  EXPECT_TRUE(grid.traversable(5, 7));   // centre (0.55, 0.75): 0.15 m
  EXPECT_TRUE(grid.traversable(7, 6));   // centre (0.75, 0.65): hypot(0.15, 0.05) = 0.158 m
  // The edge counts as a wall: column 0's centres are 0.05 m from it, column 1's 0.15 m.
  EXPECT_FALSE(grid.traversable(0, 2));
  EXPECT_TRUE(grid.traversable(1, 2));
  EXPECT_FALSE(grid.traversable(-1, 2));
  EXPECT_FALSE(grid.traversable(2, 10));
}

TEST(InflatedGridTest, CostFactorRisesLinearlyTowardsTheWalls) {
  // Cell (5, 7): clearance 0.15 (the obstacle; the edges are 0.25 m and more
  // away). Factor 1 + 2 * (1.0 - 0.15) / 1.0 = 2.7.
  const sim::DistanceField field(oneObstacle());
  const InflatedGrid grid(field, {0.1, 1.0, 2.0});
  EXPECT_NEAR(grid.costFactor(grid.index(5, 7)), 2.7, 1e-6);
  EXPECT_DOUBLE_EQ(grid.costFactorFor(1.0), 1.0);
  EXPECT_DOUBLE_EQ(grid.costFactorFor(3.0), 1.0);
  EXPECT_DOUBLE_EQ(grid.costFactorFor(0.0), 3.0);
  // Weight 0: no wall cost at all.
  const InflatedGrid flat(field, {0.1, 1.0, 0.0});
  EXPECT_DOUBLE_EQ(flat.costFactor(flat.index(5, 7)), 1.0);
}

TEST(InflatedGridTest, SegmentCostAndSafety) {
  // Along y = 0.25 from x = 0.2 to 0.4 (no obstacle nearer than the bottom
  // edge, 0.25 m): factor 1 + 2 * 0.75 = 2.5 over 0.2 m = 0.5.
  const sim::DistanceField field(oneObstacle());
  const InflatedGrid grid(field, {0.1, 1.0, 2.0});
  EXPECT_NEAR(grid.segmentCost({0.2, 0.25}, {0.4, 0.25}), 0.5, 1e-12);
  // Past the obstacle at 0.2 m: safe. Through it: not.
  EXPECT_TRUE(grid.segmentIsSafe({0.2, 0.8}, {0.8, 0.8}));
  EXPECT_FALSE(grid.segmentIsSafe({0.2, 0.55}, {0.8, 0.55}));
  // Grazing it: at y = 0.7 the centre line passes 0.1 m from the square, under 0.1225.
  EXPECT_FALSE(grid.segmentIsSafe({0.2, 0.7}, {0.8, 0.7}));
}

// Its owner (GlobalPlanner) checks the radius and the costs first: a bad one
// reaching the grid is a broken precondition, not bad input.
TEST(InflatedGridTest, AnUncheckedParameterIsAProgrammersError) {
  const sim::DistanceField field(oneObstacle());
  EXPECT_THROW(InflatedGrid(field, {-0.1, 1.0, 2.0}), sim::ProgrammerError);
  EXPECT_THROW(InflatedGrid(field, {0.1, std::nan(""), 2.0}), sim::ProgrammerError);
  EXPECT_THROW(InflatedGrid(field, {0.1, 1.0, -2.0}), sim::ProgrammerError);
}

TEST(InflatedGridTest, TheQuickTestsAnswerAsTheExactClearance) {
  // A 4 x 3 m grid of 5 cm cells with a wall row and two boxes; points over
  // it and just outside it. The constant-time paths (clearanceAtLeast and
  // costFactorAt) must give what the exact clearance gives, bit for bit.
  sim::OccupancyGrid map = testing::freeGrid(80, 60, 0.05);
  for (int x = 0; x < 80; ++x) map.set(x, 20, sim::Cell::Occupied);
  for (int y = 35; y < 40; ++y) {
    for (int x = 10; x < 14; ++x) map.set(x, y, sim::Cell::Occupied);
    map.set(60, y, sim::Cell::Occupied);
  }
  const sim::DistanceField field(map);
  const InflatedGrid grid(field, {0.3, 1.0, 2.0});
  sim::Rng rng(5);
  for (int i = 0; i < 20000; ++i) {
    const Vec2 p(rng.uniform(-0.2, 4.2), rng.uniform(-0.2, 3.2));
    const double exact = grid.clearance(p);
    EXPECT_EQ(grid.costFactorAt(p), grid.costFactorFor(exact)) << p.transpose();
    for (double c : {grid.safeClearance(), 1.0, exact, rng.uniform(0.0, 1.5)}) {
      EXPECT_EQ(grid.clearanceAtLeast(p, c), exact >= c) << p.transpose() << " " << c;
    }
  }
}

TEST(InflatedGridTest, KeptWallCandidatesGiveTheSameClearanceAndCosts) {
  // The obstacle cell (5, 5) of oneObstacle(): at (0.55, 0.75) the nearest
  // point of [0.5, 0.6]^2 is (0.55, 0.6), 0.15 m away (the edges 0.25 m and
  // more); the same with the look-ups kept, first and second time. Then the
  // wall row and boxes above: clearance and chord costs bit for bit as the
  // search without candidates gives them, the cells looked up again and again.
  const sim::DistanceField one(oneObstacle());
  const InflatedGrid small(one, {0.1, 1.0, 2.0});
  sim::NearestSquareCache kept(&one);
  EXPECT_NEAR(small.clearance({0.55, 0.75}, &kept), 0.15, 1e-12);
  EXPECT_NEAR(small.clearance({0.55, 0.75}, &kept), 0.15, 1e-12);
  EXPECT_EQ(small.clearance({0.55, 0.55}, &kept), 0.0);  // inside the obstacle
  EXPECT_EQ(small.clearance({-0.1, 0.5}, &kept), 0.0);   // outside the grid
  EXPECT_NEAR(small.segmentCost({0.2, 0.25}, {0.4, 0.25}, &kept), 0.5, 1e-12);

  sim::OccupancyGrid map = testing::freeGrid(80, 60, 0.05);
  for (int x = 0; x < 80; ++x) map.set(x, 20, sim::Cell::Occupied);
  for (int y = 35; y < 40; ++y) {
    for (int x = 10; x < 14; ++x) map.set(x, y, sim::Cell::Occupied);
  }
  const sim::DistanceField field(map);
  const InflatedGrid grid(field, {0.3, 1.0, 2.0});
  sim::NearestSquareCache walls(&field);
  sim::Rng rng(9);
  for (int i = 0; i < 5000; ++i) {
    const Vec2 a(rng.uniform(-0.2, 4.2), rng.uniform(-0.2, 3.2));
    const Vec2 b(rng.uniform(0.0, 4.0), rng.uniform(0.0, 3.0));
    EXPECT_EQ(grid.clearance(a, &walls), grid.clearance(a)) << a.transpose();
    EXPECT_EQ(grid.segmentCost(a, b, &walls), grid.segmentCost(a, b)) << a.transpose() << " " << b.transpose();
  }
  EXPECT_GT(walls.cellsKept(), 100);
  // Bound to another field: a broken precondition.
  EXPECT_THROW(grid.clearance({1.0, 1.5}, &kept), sim::ProgrammerError);
}

}  // namespace
}  // namespace lookout::planner
