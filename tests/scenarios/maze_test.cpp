// The maze generator: cell and wall counts worked out by hand for small
// mazes, a spanning tree (every cell reachable, no loop), the same bytes for
// the same seed, and maps that load through sim's ROS map reader.

#include <gtest/gtest.h>

#include <algorithm>
#include <deque>

#include "fixtures/temp_dir.hpp"
#include "lookout/scenarios/maze/maze.hpp"
#include "lookout/scenarios/maze/maze_map.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/ros_map.hpp"

namespace lookout::scenarios {
namespace {

MazeConfig config(MazeStyle style, int size, std::uint64_t seed = 1) {
  MazeConfig c;
  c.style = style;
  c.size = size;
  c.width = size;
  c.height = size;
  c.seed = seed;
  return c;
}

int innerWalls(const Maze& m) {
  return static_cast<int>(std::count_if(m.walls.begin(), m.walls.end(), [](const MazeWall& w) { return w.b >= 0; }));
}
int openWalls(const Maze& m) {
  return static_cast<int>(std::count_if(m.walls.begin(), m.walls.end(), [](const MazeWall& w) { return w.open; }));
}

// 3 x 2 squares: 6 cells; inner edges 2 per row between 3 columns (4) and 3
// between the rows (3): 7; every cell touches the outside, so 6 outer walls.
TEST(MazeLayout, RectangularThreeByTwoHasSevenInnerWalls) {
  MazeConfig c = config(MazeStyle::Rectangular, 0);
  c.width = 3;
  c.height = 2;
  const Maze m = mazeLayout(c);
  EXPECT_EQ(m.cells.size(), 6u);
  EXPECT_EQ(innerWalls(m), 7);
  EXPECT_EQ(static_cast<int>(m.walls.size()) - innerWalls(m), 6);
}

// A hexagon of side 1 triangle: 6 triangles around the centre, each sharing
// its two radial edges: 6 inner walls.
TEST(MazeLayout, HexagonalOfSideOneIsSixTriangles) {
  const Maze m = mazeLayout(config(MazeStyle::Hexagonal, 1));
  EXPECT_EQ(m.cells.size(), 6u);
  EXPECT_EQ(innerWalls(m), 6);
  // A side of 1.5 sqrt(3) = 2.598 m: the hexagon's area 6 * sqrt(3)/4 * 2.598^2 = 17.54 m^2.
  double area = 0.0;
  for (const MazeCell& cell : m.cells) area += sim::signedArea(cell.shape);
  EXPECT_NEAR(area, 6.0 * std::sqrt(3.0) / 4.0 * 6.75, 1e-9);
}

// Honeycomb of side 2: the centre hexagon and its ring of 6; 6 edges from
// the centre to the ring and 6 between ring neighbours.
TEST(MazeLayout, HoneycombOfSideTwoIsSevenHexagons) {
  const Maze m = mazeLayout(config(MazeStyle::Honeycomb, 2));
  EXPECT_EQ(m.cells.size(), 7u);
  EXPECT_EQ(innerWalls(m), 12);
  // Neighbouring centres are one cell size apart.
  EXPECT_NEAR((m.cells[0].centre - m.cells[1].centre).norm(), 1.5, 1e-9);
}

// Two rings: the centre disc and 6 sectors; 6 arcs disc-sector and 6 radial
// walls between sectors. Three rings: ring 2 has inner arc 2 pi 3 / 6 = 3.14 m
// per sector > 3 m, so 12 sectors, each sharing an arc with one ring-1 sector
// (12 walls) and 12 radial walls: 12 + 24 = 36.
TEST(MazeLayout, CircularRingsDoubleTheirSectors) {
  const Maze two = mazeLayout(config(MazeStyle::Circular, 2));
  EXPECT_EQ(two.cells.size(), 7u);
  EXPECT_EQ(innerWalls(two), 12);
  const Maze three = mazeLayout(config(MazeStyle::Circular, 3));
  EXPECT_EQ(three.cells.size(), 19u);
  EXPECT_EQ(innerWalls(three), 36);
}

TEST(MazeCarve, OpensASpanningTree) {
  for (MazeStyle style : {MazeStyle::Rectangular, MazeStyle::Hexagonal, MazeStyle::Honeycomb, MazeStyle::Circular}) {
    const Maze m = generateMaze(config(style, 4, 7));
    EXPECT_EQ(openWalls(m), static_cast<int>(m.cells.size()) - 1) << mazeStyleNames().name(style);
    for (const MazeWall& w : m.walls) EXPECT_FALSE(w.open && w.b < 0);  // the outside stays closed
  }
}

// Every cell's centre is free in the loaded map, has the corridor's
// clearance, and is reached from cell 0 by a flood fill over free cells.
TEST(MazeMap, EveryCellIsReachableInTheLoadedMap) {
  testing::TempDir dir;
  for (MazeStyle style : {MazeStyle::Rectangular, MazeStyle::Hexagonal, MazeStyle::Honeycomb, MazeStyle::Circular}) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Maze m = generateMaze(config(style, 5, seed));
      const std::string path = (dir.path() / "maze.yaml").string();
      writeMazeMap(m, path);
      const sim::OccupancyGrid grid = sim::loadRosMap(path);
      const sim::DistanceField field(grid);
      std::vector<char> seen(grid.cells().size(), 0);
      const sim::CellIndex start = grid.cellOf(m.cells[0].centre);
      std::deque<sim::CellIndex> queue{start};
      seen[grid.index(start.x(), start.y())] = 1;
      while (!queue.empty()) {
        const sim::CellIndex c = queue.front();
        queue.pop_front();
        for (const sim::CellIndex& d : {sim::CellIndex(1, 0), sim::CellIndex(-1, 0), sim::CellIndex(0, 1), sim::CellIndex(0, -1)}) {
          const sim::CellIndex n = c + d;
          if (grid.blocked(n.x(), n.y()) || seen[grid.index(n.x(), n.y())]) continue;
          seen[grid.index(n.x(), n.y())] = 1;
          queue.push_back(n);
        }
      }
      for (std::size_t i = 0; i < m.cells.size(); ++i) {
        const sim::CellIndex c = grid.cellOf(m.cells[i].centre);
        ASSERT_FALSE(grid.blocked(c.x(), c.y())) << mazeStyleNames().name(style) << " cell " << i;
        EXPECT_TRUE(seen[grid.index(c.x(), c.y())]) << mazeStyleNames().name(style) << " seed " << seed << " cell " << i;
        // (1.5 - 0.15) / 2 = 0.675 m, less a pixel for the drawing.
        EXPECT_GE(field.clearance(m.cells[i].centre), 0.675 - 0.05) << mazeStyleNames().name(style) << " cell " << i;
      }
    }
  }
}

TEST(MazeMap, SameSeedSameBytesOtherSeedOtherMaze) {
  for (MazeStyle style : {MazeStyle::Rectangular, MazeStyle::Hexagonal, MazeStyle::Honeycomb, MazeStyle::Circular}) {
    const std::string a = pgmBytes(drawMaze(generateMaze(config(style, 4, 11))).image);
    const std::string b = pgmBytes(drawMaze(generateMaze(config(style, 4, 11))).image);
    const std::string c = pgmBytes(drawMaze(generateMaze(config(style, 4, 12))).image);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
  }
}

// 8 x 8 cells of 1.5 m and a margin of 0.15 + 0.1 m: 12.5 m, 250 pixels a side.
TEST(MazeMap, YamlNamesTheImageAndTheOrigin) {
  const Maze m = generateMaze(config(MazeStyle::Rectangular, 8));
  const MazeImage drawn = drawMaze(m);
  EXPECT_EQ(drawn.image.width, 250);
  EXPECT_EQ(drawn.image.height, 250);
  const std::string yaml = mazeYaml(m, drawn, "m.pgm");
  EXPECT_NE(yaml.find("image: m.pgm\n"), std::string::npos);
  EXPECT_NE(yaml.find("origin: [-0.25, -0.25, 0.0]\n"), std::string::npos);
}

TEST(MazeConfigCheck, CorridorNarrowerThanEightyCentimetresIsRefused) {
  MazeConfig c = config(MazeStyle::Rectangular, 4);
  c.cell_size = 0.9;
  c.wall_thickness = 0.15;
  try {
    checkMazeConfig(c);
    FAIL() << "accepted a 0.75 m corridor";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.key(), "--cell");
  }
  c = config(MazeStyle::Circular, 1);
  EXPECT_THROW(checkMazeConfig(c), sim::InputError);  // a circular maze needs 2 rings
}

}  // namespace
}  // namespace lookout::scenarios
