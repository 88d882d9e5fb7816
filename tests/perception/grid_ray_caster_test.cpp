// The grid caster: exact ranges in a room and on the repository's floor plans
// (tests/fixtures/maps, geometry in its draw_maps.py) worked out on paper, no
// leak through one-pixel diagonal walls, jumps that change nothing, and
// agreement with Box2D's own ray cast on those floor plans.

#include "lookout/perception/grid_ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/geometry.hpp"
#include "lookout/sim/rng.hpp"
#include "lookout/sim/ros_map.hpp"
#include "lookout/sim/world.hpp"
#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

using sim::Vec2;
using test_worlds::kCell;

Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

TEST(GridRayCasterTest, RangesInARoomEqualTheDistanceToTheWallFace) {
  // 6 x 4 m room with a one-cell border: the free interior is
  // [0.1, 5.9] x [0.1, 3.9]. From (2.0, 1.5):
  //   +x: 5.9 - 2.0 = 3.9      -x: 2.0 - 0.1 = 1.9
  //   +y: 3.9 - 1.5 = 2.4      -y: 1.5 - 0.1 = 1.4
  //   45 deg: the top face first, 2.4 / sin 45 = 3.394113 (the right face is 3.9 * sqrt 2 away)
  //   30 deg: the right face first, 3.9 / cos 30 = 4.503332 (the top face: 2.4 / sin 30 = 4.8)
  const GridRayCaster caster(test_worlds::walledGrid(6.0, 4.0));
  const Vec2 from(2.0, 1.5);
  struct Case {
    double angle_deg;
    double range;
  };
  for (const Case c : {Case{0, 3.9}, Case{180, 1.9}, Case{90, 2.4}, Case{-90, 1.4},
                       Case{45, 2.4 / std::sin(sim::kPi / 4)}, Case{30, 3.9 / std::cos(sim::kPi / 6)}}) {
    const Vec2 d = unit(c.angle_deg * sim::kPi / 180.0);
    EXPECT_NEAR(caster.cast(from, d, 10.0), c.range, 1e-9) << c.angle_deg << " deg";
    EXPECT_NEAR(caster.castCellByCell(from, d, 10.0), c.range, 1e-9) << c.angle_deg << " deg";
  }
  // Capped at the range: the +x wall is 3.9 m away.
  EXPECT_EQ(caster.cast(from, unit(0.0), 2.0), 2.0);
}

TEST(GridRayCasterTest, StartInAWallOrOutsideTheGridReadsZero) {
  const GridRayCaster caster(test_worlds::walledGrid(6.0, 4.0));
  EXPECT_EQ(caster.cast(Vec2(0.05, 2.0), unit(0.0), 10.0), 0.0);  // in the left border cell
  EXPECT_EQ(caster.cast(Vec2(-1.0, 2.0), unit(0.0), 10.0), 0.0);  // outside the grid
}

TEST(GridRayCasterTest, CellsOutsideTheGridBlock) {
  // A grid with no walls at all, 2 m wide: from x = 0.5 a ray along +x leaves
  // the grid at x = 2.0, 1.5 m away.
  const GridRayCaster caster(sim::OccupancyGrid(20, 20, kCell, Vec2::Zero()));
  EXPECT_NEAR(caster.cast(Vec2(0.5, 1.0), unit(0.0), 10.0), 1.5, 1e-9);
}

TEST(GridRayCasterTest, RayThroughALatticeCornerBetweenTwoDiagonalCellsIsStopped) {
  // 1 m cells; cells (0, 0) and (1, 1) blocked, (1, 0) and (0, 1) free: a
  // one-pixel diagonal wall. From (1.5, 0.5) towards (-1, 1) the ray passes
  // exactly through the corner point (1, 1) that all four cells share, after
  // 0.5 * sqrt 2 = 0.707107 m, and must stop there instead of slipping into (0, 1).
  sim::OccupancyGrid grid(4, 4, 1.0, Vec2::Zero());
  grid.set(0, 0, sim::Cell::Occupied);
  grid.set(1, 1, sim::Cell::Occupied);
  const GridRayCaster caster(grid);
  const Vec2 d = Vec2(-1.0, 1.0).normalized();
  EXPECT_NEAR(caster.cast(Vec2(1.5, 0.5), d, 10.0), 0.5 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(caster.castCellByCell(Vec2(1.5, 0.5), d, 10.0), 0.5 * std::sqrt(2.0), 1e-12);
}

TEST(GridRayCasterTest, JumpThroughTheCornerOfItsFreeSquareIsStopped) {
  // 1 m cells, 20 x 20; cells (9, 8) and (8, 9) blocked, (9, 9) free. From
  // (5.5, 5.5) the nearest blocked cell is 4 away (Chebyshev), so cells
  // [2, 8] x [2, 8] are free and the ray along (1, 1) may jump to that
  // square's corner (9, 9), 3.5 * sqrt 2 = 4.949747 m away: exactly between
  // the two blocked cells, which it touches there.
  sim::OccupancyGrid grid(20, 20, 1.0, Vec2::Zero());
  grid.set(9, 8, sim::Cell::Occupied);
  grid.set(8, 9, sim::Cell::Occupied);
  const GridRayCaster caster(grid);
  EXPECT_EQ(caster.freeSpan(5, 5), 4);
  const Vec2 d = Vec2(1.0, 1.0).normalized();
  EXPECT_NEAR(caster.cast(Vec2(5.5, 5.5), d, 20.0), 3.5 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(caster.castCellByCell(Vec2(5.5, 5.5), d, 20.0), 3.5 * std::sqrt(2.0), 1e-9);
}

TEST(GridRayCasterTest, OnePixelDiagonalWallNeverLeaks) {
  // A staircase of single cells (i, i) across a 60 x 60 grid splits it in two.
  // In cell (i, i) the difference y - x (cell units) is within (-1, 1), so a
  // ray from below the wall that ends with y - x >= 1 went through it.
  sim::OccupancyGrid grid(60, 60, kCell, Vec2::Zero());
  for (int i = 0; i < 60; ++i) grid.set(i, i, sim::Cell::Occupied);
  const GridRayCaster caster(grid);
  sim::Rng rng(3);
  for (int k = 0; k < 20000; ++k) {
    const double x = rng.uniform(0.5, 5.5);
    const double y = rng.uniform(0.0, x - 0.2);  // below the staircase
    const Vec2 from(x, y);
    if (grid.blockedAt(from)) continue;
    const Vec2 d = unit(rng.uniform(-sim::kPi, sim::kPi));
    const Vec2 end = from + caster.cast(from, d, 20.0) * d;
    ASSERT_LT((end.y() - end.x()) / kCell, 1.0) << "leak from (" << x << ", " << y << ")";
  }
}

TEST(GridRayCasterTest, FreeSpanIsTheChebyshevDistanceToTheNearestBlockedCell) {
  // 21 x 21 free grid, one blocked cell at (10, 10); outside the grid counts
  // as blocked. Cell (10, 13): 3 to the blocked cell, 8 to the top edge -> 3.
  // Cell (12, 11): max(2, 1) = 2. Cell (0, 7): 1 to the outside. Cell (10, 10): 0.
  sim::OccupancyGrid grid(21, 21, kCell, Vec2::Zero());
  grid.set(10, 10, sim::Cell::Occupied);
  const GridRayCaster caster(grid);
  EXPECT_EQ(caster.freeSpan(10, 13), 3);
  EXPECT_EQ(caster.freeSpan(12, 11), 2);
  EXPECT_EQ(caster.freeSpan(0, 7), 1);
  EXPECT_EQ(caster.freeSpan(10, 10), 0);
  EXPECT_EQ(caster.freeSpan(4, 4), 5);  // 6 to (10, 10), 5 to the outside past cell 0
}

// Hand-worked ranges on each floor plan, read through loadRosMap (so through
// its origin, negate and thresholds). Both the jumping cast and the cell-by-cell
// reference must give them.
struct MapRay {
  Vec2 from;
  double angle_deg;
  double range;
  const char* why;
};

void expectRanges(const std::string& map, const std::vector<MapRay>& rays) {
  const sim::OccupancyGrid grid = sim::loadRosMap(test_worlds::testMapPath(map));
  const GridRayCaster caster(grid);
  for (const MapRay& ray : rays) {
    const Vec2 d = unit(ray.angle_deg * sim::kPi / 180.0);
    EXPECT_NEAR(caster.cast(ray.from, d, 10.0), ray.range, 1e-9) << map << ": " << ray.why;
    EXPECT_NEAR(caster.castCellByCell(ray.from, d, 10.0), ray.range, 1e-9) << map << ": " << ray.why;
  }
}

TEST(GridRayCasterTest, RangesOnTheTwoRoomsPlanMatchItsDrawing) {
  // Free interior [0.1, 7.9] x [0.1, 4.9]; dividing wall x in [4.0, 4.1],
  // door y in [2.0, 3.0].
  expectRanges("two_rooms",
               {{{3.0, 1.0}, 0, 4.0 - 3.0, "the dividing wall's west face x = 4.0"},
                {{3.0, 2.5}, 0, 7.9 - 3.0, "through the door to the east wall x = 7.9"},
                // at 20 deg y = 2.5 + 1.1 tan 20 = 2.900 < 3 at the wall's east face x = 4.1:
                // through the door; y = 2.5 + 4.9 tan 20 = 4.283 < 4.9 at x = 7.9.
                {{3.0, 2.5}, 20, 4.9 / std::cos(20 * sim::kPi / 180), "through the door at 20 deg"},
                // at 30 deg y = 2.5 + tan 30 = 3.077 > 3 at x = 4.0: the upper jamb's west face.
                {{3.0, 2.5}, 30, 1.0 / std::cos(sim::kPi / 6), "the upper jamb at 30 deg"},
                {{2.0, 2.5}, 90, 4.9 - 2.5, "the north wall y = 4.9"},
                {{2.0, 2.5}, 180, 2.0 - 0.1, "the west wall x = 0.1"}});
}

TEST(GridRayCasterTest, RangesOnTheOfficesPlanMatchItsDrawing) {
  // World frame with the origin at (-6.5, -4.0): corridor y in [-1.0, 1.0]
  // between one-cell walls, pillar [-1.4, -1.0] x [-0.2, 0.2], the doors at
  // x in [-0.5, 0.5] (north) and [-0.45, 0.45] (south), outer inner faces
  // y = +-3.4.
  expectRanges("offices",
               {{{-5.0, 0.0}, 0, -1.4 - -5.0, "the pillar's west face x = -1.4"},
                {{1.0, 0.0}, 180, 1.0 - -1.0, "the pillar's east face x = -1.0"},
                {{-5.0, 0.0}, 90, 1.0, "the one-cell north corridor wall y = 1.0 (no door at x = -5)"},
                {{-5.0, 0.0}, -90, 1.0, "the one-cell south corridor wall y = -1.0 (no door at x = -5)"},
                {{0.0, 0.0}, 90, 3.4, "through the north door to the outer wall y = 3.4"},
                {{0.0, 0.0}, -90, 3.4, "through the south door to the outer wall y = -3.4"}});
}

TEST(GridRayCasterTest, RangesOnTheLCorridorPlanMatchItsDrawing) {
  // Drawn negated: the floor reads free and the grey post occupied only
  // through the YAML's negate 1, free_thresh 0.25 and occupied_thresh 0.5.
  // Legs [0.6, 7.4] x [0.6, 2.2] and [5.8, 7.4] x [0.6, 7.4]; post
  // [6.6, 7.0] x [1.0, 1.4].
  expectRanges("l_corridor",
               {{{1.0, 1.2}, 0, 6.6 - 1.0, "the post's west face x = 6.6"},
                {{1.0, 1.8}, 0, 7.4 - 1.0, "above the post, the east wall x = 7.4"},
                {{1.0, 1.8}, 90, 2.2 - 1.8, "the leg's north wall y = 2.2"},
                {{6.8, 7.0}, -90, 7.0 - 1.4, "down the other leg, the post's top face y = 1.4"},
                {{6.2, 7.0}, -90, 7.0 - 0.6, "down the other leg, the south wall y = 0.6"},
                {{6.2, 7.0}, 90, 7.4 - 7.0, "the leg's end y = 7.4"}});
}

TEST(GridRayCasterTest, RangesOnThePillarHallPlanMatchItsDrawing) {
  // 2.5 cm cells. The disc about (3.75, 1.5), radius 0.25 m: in cell units
  // centre (150, 60), radius 10; in column 150 (x in [3.75, 3.775)) the lowest
  // cell j with centre (0.5, j + 0.5 - 60) within 10 is j = 50
  // (0.25 + 9.5^2 = 90.5 <= 100; j = 49: 0.25 + 10.5^2 > 100), its bottom at
  // y = 50 * 0.025 = 1.25.
  // The diagonal screen holds the cells (256 + k, 195 - k), i + j = 451. The
  // 45 deg ray from the lattice point (6.0, 3.5) = (240, 140) runs through the
  // corners (240 + m, 140 + m); the cells about corner m sum to at most
  // 2m + 380, which first reaches 451 at m = 36, the corner (6.9, 4.4) that
  // the screen's cells (275, 176) and (276, 175) share: the ray stops there,
  // 0.9 sqrt 2 away, instead of slipping between them. From (6.0, 3.5125) the
  // 45 deg ray y = x - 2.4875 meets y = 4.4, the bottom of cell (275, 176), at
  // x = 6.8875 (inside its [6.875, 6.9)), 0.8875 sqrt 2 away.
  expectRanges("pillar_hall",
               {{{3.76, 0.5}, 90, 1.25 - 0.5, "the round pillar's lowest cell"},
                {{0.5, 1.51}, 0, 1.55 - 0.5, "the square pillar's west face x = 1.55"},
                {{6.0, 3.5}, 45, 0.9 * std::sqrt(2.0), "the screen's corner (6.9, 4.4)"},
                {{6.0, 3.5125}, 45, 0.8875 * std::sqrt(2.0), "the screen's cell (275, 176)"},
                {{3.76, 2.5}, -90, 2.5 - 1.75, "the round pillar's highest cell, j = 69, top y = 1.75"}});
}

TEST(GridRayCasterTest, JumpsGiveExactlyTheCellByCellRangesOnTheTestMaps) {
  for (const auto& path : test_worlds::testMapPaths()) {
    const sim::OccupancyGrid grid = sim::loadRosMap(path);
    const GridRayCaster caster(grid);
    sim::Rng rng(11);
    int cast_rays = 0;
    while (cast_rays < 3000) {
      const Vec2 from = test_worlds::randomPointOn(grid, rng);
      if (grid.blockedAt(from)) continue;
      const Vec2 d = unit(rng.uniform(-sim::kPi, sim::kPi));
      ASSERT_NEAR(caster.cast(from, d, 7.0), caster.castCellByCell(from, d, 7.0), 1e-9) << path;
      ++cast_rays;
    }
  }
}

TEST(GridRayCasterTest, AgreesWithBox2DRayCastToWithinOneCell) {
  // Box2D's world holds the same blocked cells as merged boxes; it has no
  // cells outside the grid, so where Box2D sees nothing the grid caster must
  // read the full range or stop at the grid's edge.
  for (const auto& path : test_worlds::testMapPaths()) {
    const sim::OccupancyGrid grid = sim::loadRosMap(path);
    const sim::DistanceField field(grid);
    const sim::World world(sim::WorldConfig{}, grid, {});
    const GridRayCaster caster(grid);
    const double range = 7.0;
    const double cell = grid.resolution();
    sim::Rng rng(5);
    int hits = 0;
    for (int origins = 0; origins < 50;) {
      const Vec2 from = test_worlds::randomPointOn(grid, rng);
      if (field.clearance(from) < 2.0 * cell) continue;
      ++origins;
      for (int k = 0; k < 90; ++k) {
        const Vec2 d = unit(k * 4.0 * sim::kPi / 180.0 + 0.01);
        const double mine = caster.cast(from, d, range);
        const auto fraction = world.rayCastStatic(from, from + range * d);
        if (fraction) {
          ++hits;
          ASSERT_NEAR(mine, *fraction * range, cell) << path << " from (" << from.x() << ", " << from.y() << ")";
        } else if (mine < range) {
          const sim::CellIndex beyond = grid.cellOf(from + (mine + 1e-6) * d);
          ASSERT_FALSE(grid.inBounds(beyond.x(), beyond.y())) << path << ": a grid hit that Box2D misses";
        }
      }
    }
    EXPECT_GT(hits, 2000) << path;  // most of the 4500 rays meet a wall within 7 m
  }
}

}  // namespace
}  // namespace lookout::perception
