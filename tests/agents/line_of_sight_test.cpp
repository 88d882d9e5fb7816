// The grid traversal visits every cell a segment touches (corners included),
// so a one-cell diagonal wall blocks sight; the field of view is +-fov/2.

#include "lookout/agents/line_of_sight.hpp"

#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "agents_fixture.hpp"

namespace lookout::agents {
namespace {

using Cells = std::vector<std::pair<int, int>>;

Cells visited(const sim::OccupancyGrid& grid, const Vec2& a, const Vec2& b) {
  Cells cells;
  traverseCells(grid, a, b, [&](int cx, int cy) {
    cells.emplace_back(cx, cy);
    return true;
  });
  return cells;
}

// Does segment a-b meet the closed square of cell (cx, cy), grown by a
// nanometre for rounding? (Brute force.)
bool touches(const sim::OccupancyGrid& grid, const Vec2& a, const Vec2& b, int cx, int cy) {
  const double grow = 1e-9;
  const double r = grid.resolution() + 2 * grow;
  const Vec2 lo = grid.origin() + Vec2(cx * grid.resolution() - grow, cy * grid.resolution() - grow);
  const Vec2 c[4] = {lo, lo + Vec2(r, 0), lo + Vec2(r, r), lo + Vec2(0, r)};
  const auto inside = [&](const Vec2& p) {
    return p.x() >= lo.x() && p.x() <= lo.x() + r && p.y() >= lo.y() && p.y() <= lo.y() + r;
  };
  if (inside(a) || inside(b)) return true;
  for (int k = 0; k < 4; ++k) {
    if (sim::segmentsIntersect(a, b, c[k], c[(k + 1) % 4])) return true;
  }
  return false;
}

const sim::OccupancyGrid kUnitGrid(10, 10, 1.0, Vec2::Zero());

TEST(GridTraversal, VisitsTheCellsOfASlopeInOrder) {
  // y = 0.5 + (x - 0.5) / 2 from (0.5, 0.5) to (2.5, 1.5): x = 1 at y = 0.75
  // (into cell (1, 0)), y = 1 at x = 1.5 (into (1, 1)), x = 2 at y = 1.25
  // (into (2, 1)), the end.
  EXPECT_EQ(visited(kUnitGrid, {0.5, 0.5}, {2.5, 1.5}), (Cells{{0, 0}, {1, 0}, {1, 1}, {2, 1}}));
}

TEST(GridTraversal, ThroughACornerVisitsBothCellsBesideIt) {
  // The diagonal from (0.5, 0.5) to (1.5, 1.5) goes through the corner (1, 1):
  // it touches (1, 0) and (0, 1) there as well as (0, 0) and (1, 1).
  EXPECT_EQ(visited(kUnitGrid, {0.5, 0.5}, {1.5, 1.5}), (Cells{{0, 0}, {1, 0}, {0, 1}, {1, 1}}));
  // The same backwards, from the upper-left: (1, 1), then the two beside the
  // corner (stepping x first, then y), then (0, 0).
  EXPECT_EQ(visited(kUnitGrid, {1.5, 1.5}, {0.5, 0.5}), (Cells{{1, 1}, {0, 1}, {1, 0}, {0, 0}}));
}

TEST(GridTraversal, OneCellForAPointAndAlongAnAxis) {
  EXPECT_EQ(visited(kUnitGrid, {3.2, 4.7}, {3.2, 4.7}), (Cells{{3, 4}}));
  // Straight down from (2.5, 3.5) to (2.5, 0.5): rows 3, 2, 1, 0 of column 2.
  EXPECT_EQ(visited(kUnitGrid, {2.5, 3.5}, {2.5, 0.5}), (Cells{{2, 3}, {2, 2}, {2, 1}, {2, 0}}));
}

TEST(GridTraversal, MatchesBruteForceOnAResolutionOfFiveCentimetres) {
  // Against a brute-force test of each cell's closed square: every cell the
  // traversal visits touches the segment, and every cell a dense sampling of
  // the segment lands in is visited. Segments with awkward slopes, some
  // through cell corners (0.05 m steps on both axes).
  const sim::OccupancyGrid grid(100, 100, 0.05, Vec2(-2.5, -2.5));
  const std::vector<std::pair<Vec2, Vec2>> segments = {
      {{-2.0, -1.9}, {2.2, 1.7}}, {{1.93, -0.41}, {-1.07, 2.31}}, {{-1.0, -1.0}, {1.0, 1.0}},
      {{0.55, 0.45}, {0.45, 0.55}}, {{-2.3, 0.0}, {2.3, 0.01}}, {{0.01, 2.2}, {0.0, -2.2}},
      {{-0.125, -0.125}, {1.375, 0.625}}};
  for (const auto& [a, b] : segments) {
    const Cells cells = visited(grid, a, b);
    const std::set<std::pair<int, int>> set(cells.begin(), cells.end());
    EXPECT_EQ(set.size(), cells.size()) << "a cell visited twice";
    for (const auto& [cx, cy] : cells) {
      EXPECT_TRUE(touches(grid, a, b, cx, cy)) << "cell " << cx << "," << cy << " off the segment";
    }
    for (int k = 0; k <= 20000; ++k) {
      const Vec2 p = a + (b - a) * (k / 20000.0);
      const sim::CellIndex c = grid.cellOf(p);
      EXPECT_TRUE(set.count({c.x(), c.y()})) << "missed cell " << c.x() << "," << c.y();
    }
  }
}

// A diagonal wall one cell thick: cells (k, k), touching only at corners.
sim::OccupancyGrid diagonalWall() {
  sim::OccupancyGrid grid(20, 20, 0.1, Vec2::Zero());
  for (int k = 0; k < 20; ++k) grid.set(k, k, sim::Cell::Occupied);
  return grid;
}

TEST(LineOfSight, ADiagonalOneCellWallDoesNotLeakAtItsCorners) {
  const sim::OccupancyGrid grid = diagonalWall();
  // From the centre of free cell (5, 4) to that of free cell (4, 5): the
  // segment passes only through the corner (0.5, 0.5) shared with the wall
  // cells (4, 4) and (5, 5), so it is blocked.
  EXPECT_FALSE(lineOfSight(grid, {0.55, 0.45}, {0.45, 0.55}));
  // Across the wall along the anti-diagonal, through the corners (1, 1) etc.:
  // (1.85, 0.15) to (0.15, 1.85) crosses the diagonal at (1.0, 1.0).
  EXPECT_FALSE(lineOfSight(grid, {1.85, 0.15}, {0.15, 1.85}));
  // Across it at a shallow angle, through cell interiors.
  EXPECT_FALSE(lineOfSight(grid, {1.95, 0.05}, {0.05, 0.8}));
  // Alongside it, y = x - 0.2, never in a cell (k, k): clear.
  EXPECT_TRUE(lineOfSight(grid, {0.25, 0.05}, {1.95, 1.75}));
}

TEST(LineOfSight, AWallBetweenBlocksAndTheGridsOutsideDoesNot) {
  sim::OccupancyGrid grid = testing::freeGrid(4.0, 2.0, 0.05, Vec2::Zero());
  testing::fillBox(grid, {2.0, 0.0}, {2.1, 1.0});  // a wall across the lower half at x = 2
  EXPECT_FALSE(lineOfSight(grid, {1.0, 0.5}, {3.0, 0.5}));
  EXPECT_TRUE(lineOfSight(grid, {1.0, 1.5}, {3.0, 1.5}));   // above the wall's end
  EXPECT_TRUE(lineOfSight(grid, {1.0, 0.5}, {1.0, 1.5}));   // not crossing x = 2
  EXPECT_TRUE(lineOfSight(grid, {-5.0, 3.0}, {9.0, 3.0}));  // wholly beyond the grid
  // From beyond the grid to inside it, through the wall: blocked.
  EXPECT_FALSE(lineOfSight(grid, {9.0, 0.5}, {1.0, 0.5}));
  EXPECT_FALSE(lineOfSight(grid, {NAN, 0.5}, {1.0, 0.5}));
}

TEST(FieldOfView, HalfTheAngleEachSideOfTheHeadingWithinRange) {
  const double pi = sim::kPi;
  const double deg = pi / 180.0;
  // Heading +x, 180 degrees: 89 degrees off is in, 91 off is out.
  EXPECT_TRUE(inFieldOfView({0, 0}, 0.0, pi, 20.0, {1.0, 0.0}));
  EXPECT_TRUE(inFieldOfView({0, 0}, 0.0, pi, 20.0, {std::cos(89 * deg), std::sin(89 * deg)}));
  EXPECT_FALSE(inFieldOfView({0, 0}, 0.0, pi, 20.0, {std::cos(91 * deg), -std::sin(91 * deg)}));
  EXPECT_FALSE(inFieldOfView({0, 0}, 0.0, pi, 20.0, {-1.0, 0.0}));
  // Heading 170 degrees: a target at -170 degrees is 20 degrees off (across the wrap).
  EXPECT_TRUE(inFieldOfView({0, 0}, 170 * deg, 50 * deg, 20.0, {std::cos(-170 * deg), std::sin(-170 * deg)}));
  EXPECT_FALSE(inFieldOfView({0, 0}, 170 * deg, 30 * deg, 20.0, {std::cos(-170 * deg), std::sin(-170 * deg)}));
  // Range: 20 m in, 20.5 m out.
  EXPECT_TRUE(inFieldOfView({1, 1}, 0.0, pi, 20.0, {21.0, 1.0}));
  EXPECT_FALSE(inFieldOfView({1, 1}, 0.0, pi, 20.0, {21.5, 1.0}));
  // A full circle sees straight behind.
  EXPECT_TRUE(inFieldOfView({0, 0}, 0.0, 2 * pi, 20.0, {-1.0, 0.0}));
}

}  // namespace
}  // namespace lookout::agents
