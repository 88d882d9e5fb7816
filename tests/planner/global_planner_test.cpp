// Global planner: A* lengths on hand-made grids, worked out cell by cell in the
// comments, the shortcut and resampling, gaps, enclosed goals, snapping, and
// the wall cost keeping the path in the middle of a corridor.

#include "lookout/planner/global/global_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner_test_maps.hpp"

namespace lookout::planner {
namespace {

using testing::freeGrid;
using testing::minClearanceAlong;
using testing::occupy;
using testing::yAtX;

constexpr double kSqrt2 = 1.41421356237309504880;

// Radius 0.1 m on a 0.1 m grid: a cell is traversable when its centre is at
// least sqrt(0.1^2 + 0.1^2 / 2) = 0.1225 m from every obstacle square and the
// grid's edge. A neighbour of an obstacle (0.05 m, or 0.0707 m diagonally) is
// not; two cells away (0.15 m) is. So the inflation is one cell all round, and
// the edge cells themselves are blocked.
GlobalPlannerConfig lengthOnly() {
  GlobalPlannerConfig config;
  config.cost_weight = 0.0;
  return config;
}
sim::RobotDescription small() {
  sim::RobotDescription robot;
  robot.radius = 0.1;
  return robot;
}
const sim::RobotDescription kPr2;  // radius 0.34 m

void expectSpacingAtMost(const std::vector<Vec2>& points, double step) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    EXPECT_LE((points[i] - points[i - 1]).norm(), step + 1e-12)
        << "between points " << i - 1 << " and " << i;
  }
}

TEST(GlobalPlannerTest, OpenGridRawPathHasTheOctileLength) {
  // 20 x 20 cells of 0.1 m, nothing inside. From cell (2, 2) to cell (17, 10):
  // dx = 15, dy = 8, octile = 8 diagonals + 7 straights
  // = (8 sqrt2 + 7) * 0.1 = 1.8314 m. The straight chord is
  // sqrt(1.5^2 + 0.8^2) = 1.7 m and stays 0.25 m from the edge, so the
  // shortcut keeps only the two ends, cut into 17 pieces of exactly 0.1 m.
  const sim::DistanceField field(freeGrid(20, 20, 0.1));
  const GlobalPlanner planner(field, lengthOnly(), small());
  const GlobalPath path = planner.plan({0.25, 0.25}, {1.75, 1.05});

  ASSERT_TRUE(path.found) << path.reason;
  EXPECT_TRUE(path.reason.empty());
  EXPECT_NEAR(path.raw_length, (8 * kSqrt2 + 7) * 0.1, 1e-9);
  EXPECT_NEAR(path.raw_cost, (8 * kSqrt2 + 7) * 0.1, 1e-6);  // no wall cost: cost = length
  // Any order of the 8 diagonal and 7 straight steps is as short; the points
  // run from the start to the goal either way.
  ASSERT_GE(path.raw_points.size(), 3u);
  EXPECT_NEAR((path.raw_points.front() - Vec2(0.25, 0.25)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.raw_points.back() - Vec2(1.75, 1.05)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(path.length, 1.7, 1e-9);
  ASSERT_EQ(path.points.size(), 18u);
  EXPECT_NEAR((path.points.front() - Vec2(0.25, 0.25)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.points.back() - Vec2(1.75, 1.05)).norm(), 0.0, 1e-12);
  expectSpacingAtMost(path.points, 0.1);
}

TEST(GlobalPlannerTest, StraightRunHasItsLengthAndTwoTurningPoints) {
  // Cell (2, 5) to cell (15, 5): 13 straight steps, 1.3 m, before and after.
  const sim::DistanceField field(freeGrid(20, 20, 0.1));
  const GlobalPath path = GlobalPlanner(field, lengthOnly(), small()).plan({0.25, 0.55}, {1.55, 0.55});
  ASSERT_TRUE(path.found) << path.reason;
  EXPECT_NEAR(path.raw_length, 1.3, 1e-9);
  EXPECT_EQ(path.raw_points.size(), 2u);
  EXPECT_NEAR(path.length, 1.3, 1e-9);
  EXPECT_EQ(path.points.size(), 14u);
}

TEST(GlobalPlannerTest, WallWithOneGapForcesTheHandComputedDetour) {
  // 30 x 30 cells of 0.1 m. Wall on row 15 (y 1.5..1.6) except cells 5..9 (a
  // gap 0.5 m wide, x 0.5..1.0). Inflated by one cell, rows 14..16 are blocked
  // except columns 6..8. Start cell (20, 5), goal cell (20, 25).
  // The path must enter row 14 from row 13 within columns 6..8 (a diagonal from
  // (9, 13) would cut the blocked corner (9, 14)) and leave row 16 the same way:
  //   (20, 5) -> (8, 13): dx 12, dy 8 = 8 sqrt2 + 4
  //   (8, 13) -> (8, 17): 4 straight
  //   (8, 17) -> (20, 25): 8 sqrt2 + 4
  // raw = (16 sqrt2 + 12) * 0.1 = 3.4627 m.
  // Shortened, it cannot beat going round the wall's end at x = 1.0 with 0.1 m to
  // spare: |start - (0.9, 1.5)| + 0.1 + |(0.9, 1.6) - goal|
  // = 2 sqrt(1.15^2 + 0.95^2) + 0.1 = 3.0833 m.
  sim::OccupancyGrid grid = freeGrid(30, 30, 0.1);
  occupy(grid, 0, 15, 4, 15);
  occupy(grid, 10, 15, 29, 15);
  const sim::DistanceField field(grid);
  const GlobalPlanner planner(field, lengthOnly(), small());
  const Vec2 start(2.05, 0.55);
  const Vec2 goal(2.05, 2.55);
  const GlobalPath path = planner.plan(start, goal);

  ASSERT_TRUE(path.found) << path.reason;
  EXPECT_NEAR(path.raw_length, (16 * kSqrt2 + 12) * 0.1, 1e-9);
  EXPECT_LE(path.length, path.raw_length + 1e-12);
  EXPECT_GE(path.length, 2 * std::hypot(1.15, 0.95) + 0.1 - 1e-9);
  EXPECT_LT(path.length, path.raw_length - 0.1);  // the shortcut did shorten it
  // Never through the inflated wall: the whole polyline, sampled every 2 mm.
  EXPECT_GE(minClearanceAlong(path.points, field), 0.1);
  for (const Vec2& p : path.points) EXPECT_GE(field.clearance(p), 0.1);
  expectSpacingAtMost(path.points, 0.1);
  EXPECT_NEAR((path.points.front() - start).norm(), 0.0, 1e-12);
  EXPECT_NEAR((path.points.back() - goal).norm(), 0.0, 1e-12);

  // Without the shortcut the output is the raw path, resampled.
  GlobalPlannerConfig raw_only = lengthOnly();
  raw_only.shortcut = false;
  const GlobalPath unshortened = GlobalPlanner(field, raw_only, small()).plan(start, goal);
  ASSERT_TRUE(unshortened.found);
  EXPECT_NEAR(unshortened.length, (16 * kSqrt2 + 12) * 0.1, 1e-9);
  EXPECT_GE(minClearanceAlong(unshortened.points, field), 0.1);
}

TEST(GlobalPlannerTest, TheGoalFieldGivesTheLeastCostPathsAndSearchesOncePerGoal) {
  // The wall with one gap of the test above: from (20, 5) to (20, 25) the
  // least cost is (16 sqrt2 + 12) * 0.1 m. From a second start, cell (3, 3):
  // (3, 3) -> (8, 8) 5 diagonals, (8, 8) -> (8, 17) 9 straights, (8, 17) ->
  // (20, 25) 8 diagonals and 4 straights: (13 sqrt2 + 13) * 0.1 m. The
  // field is searched at the first plan only (all 28 x 28 - inflated cells),
  // and a new goal searches again.
  sim::OccupancyGrid grid = freeGrid(30, 30, 0.1);
  occupy(grid, 0, 15, 4, 15);
  occupy(grid, 10, 15, 29, 15);
  const sim::DistanceField field(grid);
  GlobalPlannerConfig config = lengthOnly();
  config.search = GlobalSearch::GoalField;
  const GlobalPlanner planner(field, config, small());
  const Vec2 goal(2.05, 2.55);
  const GlobalPath first = planner.plan({2.05, 0.55}, goal);
  const GlobalPath second = planner.plan({0.35, 0.35}, goal);
  const GlobalPath moved = planner.plan({0.35, 0.35}, {2.05, 2.45});

  ASSERT_TRUE(first.found) << first.reason;
  ASSERT_TRUE(second.found) << second.reason;
  EXPECT_NEAR(first.raw_cost, (16 * kSqrt2 + 12) * 0.1, 1e-9);
  EXPECT_NEAR(second.raw_cost, (13 * kSqrt2 + 13) * 0.1, 1e-9);
  EXPECT_GT(first.expanded_cells, 500);  // every reachable cell: 28 x 28 less the wall's 3 rows
  EXPECT_EQ(second.expanded_cells, 0);
  EXPECT_GT(moved.expanded_cells, 500);
  EXPECT_GE(minClearanceAlong(second.points, field), 0.1);
  EXPECT_NEAR((second.points.back() - goal).norm(), 0.0, 1e-12);
  // A* agrees on the cost.
  const GlobalPath astar = GlobalPlanner(field, lengthOnly(), small()).plan({0.35, 0.35}, goal);
  EXPECT_NEAR(astar.raw_cost, second.raw_cost, 1e-9);
}

TEST(GlobalPlannerTest, DiagonalStepsDoNotCutBlockedCorners) {
  // 14 x 14 cells of 0.1 m, radius 0.1. Obstacle cells on the anti-diagonal
  // cx + cy = 13 every third cell: (1, 12), (4, 9), (7, 6), (10, 3), (13, 0).
  // Inflated by one cell, every cell of that diagonal is blocked, while the
  // cells either side of it, e.g. (5, 7) and (6, 8), are free: (5, 7) is
  // 0.158 m from (4, 9) and from (7, 6). Crossing takes a diagonal step like
  // (5, 7) -> (6, 8), which passes between the blocked (6, 7) and (5, 8):
  // refused, so no path. (The rule is conservative: the gap between the corners
  // of (4, 9) and (7, 6) is 0.28 m, wider than the 0.2 m robot.)
  sim::OccupancyGrid grid = freeGrid(14, 14, 0.1);
  for (int cx = 1; cx <= 13; cx += 3) grid.set(cx, 13 - cx, sim::Cell::Occupied);
  const sim::DistanceField field(grid);
  const GlobalPlanner planner(field, lengthOnly(), small());
  EXPECT_TRUE(planner.inflatedGrid().traversable(5, 7));
  EXPECT_TRUE(planner.inflatedGrid().traversable(6, 8));
  EXPECT_FALSE(planner.inflatedGrid().traversable(6, 7));
  EXPECT_FALSE(planner.inflatedGrid().traversable(5, 8));

  const GlobalPath path = planner.plan({0.35, 0.35}, {1.05, 1.05});
  EXPECT_FALSE(path.found);
  EXPECT_NE(path.reason.find("cannot be reached"), std::string::npos) << path.reason;
  EXPECT_TRUE(path.points.empty());
}

TEST(GlobalPlannerTest, NoPathThroughAGapNarrowerThanTheRobot) {
  // 4 m x 4 m at 0.05 m, a wall on row 40 (y 2.0..2.05). Robot radius 0.34 m,
  // diameter 0.68 m. A 0.6 m gap (cells 34..45 free) leaves at most 0.3 m of
  // clearance at its middle: blocked. A 0.8 m gap (cells 32..47 free) leaves
  // 0.4 m >= 0.342 m: passable, and the path keeps 0.34 m everywhere.
  auto wallWithGap = [](int first_free, int last_free) {
    sim::OccupancyGrid grid = freeGrid(80, 80, 0.05);
    occupy(grid, 0, 40, first_free - 1, 40);
    occupy(grid, last_free + 1, 40, 79, 40);
    return grid;
  };
  GlobalPlannerConfig config;  // for the PR2, radius 0.34
  const Vec2 start(2.0, 0.8);
  const Vec2 goal(2.0, 3.2);

  const sim::DistanceField narrow(wallWithGap(34, 45));
  const GlobalPath blocked = GlobalPlanner(narrow, config, kPr2).plan(start, goal);
  EXPECT_FALSE(blocked.found);
  EXPECT_FALSE(blocked.reason.empty());

  const sim::DistanceField wide(wallWithGap(32, 47));
  const GlobalPath open = GlobalPlanner(wide, config, kPr2).plan(start, goal);
  ASSERT_TRUE(open.found) << open.reason;
  EXPECT_GE(minClearanceAlong(open.points, wide), 0.34);
  // Through the gap: 2.4 m straight up, the gap centred on x = 2.0.
  EXPECT_NEAR(open.length, 2.4, 1e-9);
}

TEST(GlobalPlannerTest, EnclosedGoalGivesNoPathWithAReason) {
  // A one-cell ring of wall, cells 30..50 on each side, the goal at its centre
  // (cell (40, 40), 0.475 m from the ring: a free cell, but shut in).
  sim::OccupancyGrid grid = freeGrid(80, 80, 0.05);
  occupy(grid, 30, 30, 50, 30);
  occupy(grid, 30, 50, 50, 50);
  occupy(grid, 30, 30, 30, 50);
  occupy(grid, 50, 30, 50, 50);
  const Vec2 start(0.6, 0.6);
  const Vec2 goal(2.025, 2.025);
  const sim::DistanceField closed(grid);
  const GlobalPath none = GlobalPlanner(closed, {}, kPr2).plan(start, goal);
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.reason.find("goal"), std::string::npos) << none.reason;
  EXPECT_NE(none.reason.find("cannot be reached"), std::string::npos) << none.reason;
  EXPECT_GT(none.expanded_cells, 0);

  // Control: open the top side over 0.8 m (cells 33..48) and the goal is reached.
  for (int cx = 33; cx <= 48; ++cx) grid.set(cx, 50, sim::Cell::Free);
  const sim::DistanceField opened(grid);
  const GlobalPath path = GlobalPlanner(opened, {}, kPr2).plan(start, goal);
  ASSERT_TRUE(path.found) << path.reason;
  EXPECT_GE(minClearanceAlong(path.points, opened), 0.34);
}

TEST(GlobalPlannerTest, StartInsideTheInflatedWallSnapsToTheNearestFreeCell) {
  // Wall x 0..0.2 (cells 0..3). The start (0.4, 1.99) has 0.2 m of clearance,
  // less than 0.342. Free centres need x - 0.2 >= 0.342, the first is column 11
  // (x = 0.575); the nearest row centre to y = 1.99 is row 39 (y = 1.975).
  sim::OccupancyGrid grid = freeGrid(80, 80, 0.05);
  occupy(grid, 0, 0, 3, 79);
  const sim::DistanceField field(grid);
  const GlobalPath path = GlobalPlanner(field, {}, kPr2).plan({0.4, 1.99}, {3.0, 2.0});
  ASSERT_TRUE(path.found) << path.reason;
  EXPECT_TRUE(path.start_snapped);
  EXPECT_FALSE(path.goal_snapped);
  EXPECT_NEAR(path.start.x(), 0.575, 1e-9);
  EXPECT_NEAR(path.start.y(), 1.975, 1e-9);
  EXPECT_NEAR((path.points.front() - path.start).norm(), 0.0, 1e-12);
  EXPECT_GE(minClearanceAlong(path.points, field), 0.34);
}

TEST(GlobalPlannerTest, StartTooDeepInAWallOrOffTheMapGivesAReason) {
  // Wall x 0..1.55 (cells 0..30): from (0.5, 2.0) the nearest free centre is
  // more than 1.3 m away, beyond the 0.5 m snap radius.
  sim::OccupancyGrid grid = freeGrid(80, 80, 0.05);
  occupy(grid, 0, 0, 30, 79);
  const sim::DistanceField field(grid);
  const GlobalPlanner planner(field, {}, kPr2);

  const GlobalPath inside = planner.plan({0.5, 2.0}, {3.0, 2.0});
  EXPECT_FALSE(inside.found);
  EXPECT_NE(inside.reason.find("start"), std::string::npos) << inside.reason;
  EXPECT_NE(inside.reason.find("inside the walls"), std::string::npos) << inside.reason;

  const GlobalPath outside = planner.plan({3.0, 2.0}, {9.0, 2.0});
  EXPECT_FALSE(outside.found);
  EXPECT_NE(outside.reason.find("goal"), std::string::npos) << outside.reason;
  EXPECT_NE(outside.reason.find("outside the map"), std::string::npos) << outside.reason;

  const GlobalPath nan = planner.plan({std::nan(""), 2.0}, {3.0, 2.0});
  EXPECT_FALSE(nan.found);
  EXPECT_FALSE(nan.reason.empty());
}

TEST(GlobalPlannerTest, WallCostKeepsThePathInTheMiddleOfACorridor) {
  // A corridor 10.2 m long and 2.0 m wide (free y 0.1..2.1, so its middle is
  // y = 1.1 and its half-width 1.0 = cost_distance), at 0.05 m. Start and goal
  // both 0.45 m from the lower wall. By length alone the path runs straight at
  // y = 0.55. With the wall cost, staying 0.55 m off the middle costs
  // 2 * 0.55 = 1.1 extra metres per metre, so the path moves over: at mid
  // corridor (x = 5.2) it is within a cell (0.05 m) of y = 1.1.
  sim::OccupancyGrid grid = freeGrid(208, 44, 0.05);
  occupy(grid, 0, 0, 207, 1);
  occupy(grid, 0, 42, 207, 43);
  occupy(grid, 0, 0, 1, 43);
  occupy(grid, 206, 0, 207, 43);
  const sim::DistanceField field(grid);
  const Vec2 start(0.6, 0.55);
  const Vec2 goal(9.9, 0.55);

  GlobalPlannerConfig no_cost;
  no_cost.cost_weight = 0.0;
  const GlobalPath straight = GlobalPlanner(field, no_cost, kPr2).plan(start, goal);
  ASSERT_TRUE(straight.found) << straight.reason;
  EXPECT_NEAR(yAtX(straight.points, 5.2), 0.55, 1e-9);

  const GlobalPath middle = GlobalPlanner(field, {}, kPr2).plan(start, goal);  // cost_weight 2, distance 1
  ASSERT_TRUE(middle.found) << middle.reason;
  EXPECT_NEAR(yAtX(middle.points, 5.2), 1.1, 0.05);
  EXPECT_NEAR(field.clearance({5.2, yAtX(middle.points, 5.2)}), 1.0, 0.05);
  EXPECT_GE(minClearanceAlong(middle.points, field), 0.34);
  EXPECT_LE(middle.length, middle.raw_length + 1e-12);
}

TEST(GlobalPlannerTest, BadConfigurationIsRejected) {
  const sim::DistanceField field(freeGrid(10, 10, 0.1));
  sim::RobotDescription negative;
  negative.radius = -0.1;
  EXPECT_THROW(GlobalPlanner(field, {}, negative), std::invalid_argument);
  GlobalPlannerConfig nan_cost;
  nan_cost.cost_weight = std::nan("");
  EXPECT_THROW(GlobalPlanner(field, nan_cost, kPr2), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::planner
