#pragma once
// Random mazes like those the paper's Table I used (razimantv/mazegenerator's
// four styles, our own generator): cells laid out by style, a spanning tree
// carved by a seeded depth-first search, drawn as a ROS map (YAML + PGM).
// All randomness comes from the seed: the same config gives the same bytes.
//
// Design note: every style is reduced to one form, cells as polygons and
// walls as the segments two cells (or one cell and the outside) share, so
// that carving, drawing and the reachability test are written once. Curved
// walls (circular style) are polylines sampled on one angle grid for the
// whole maze, so the cells on either side of an arc meet at the same points.

#include <cstdint>
#include <string>
#include <vector>

#include "lookout/sim/geometry.hpp"
#include "lookout/sim/name_table.hpp"

namespace lookout::scenarios {

// rectangular: square cells in a width x height grid. hexagonal: triangular
// cells filling a hexagon. honeycomb: hexagonal cells filling a hexagon.
// circular: rings of annular sectors around a centre disc.
enum class MazeStyle { Rectangular, Hexagonal, Honeycomb, Circular };
const sim::NameTable<MazeStyle>& mazeStyleNames();

struct MazeConfig {
  MazeStyle style = MazeStyle::Rectangular;
  int width = 8;              // cells across (rectangular)
  int height = 8;             // cells up (rectangular)
  int size = 4;               // hexagon side in cells (hexagonal, honeycomb) or rings (circular)
  double cell_size = 1.5;     // m between the centres of neighbouring cells (the paper: 1.5 m)
  double wall_thickness = 0.15;  // m
  double resolution = 0.05;   // m per pixel
  std::uint64_t seed = 1;
};

// Throws sim::InputError (file "lookout maze", the option as key) for a
// config that cannot make a maze: sizes below 1 (or above 200), a cell that
// leaves less than 0.8 m of free corridor, a wall thinner than two pixels.
void checkMazeConfig(const MazeConfig& config);

struct MazeCell {
  sim::Polygon shape;         // counter-clockwise
  sim::Vec2 centre = sim::Vec2::Zero();  // a point well inside the cell
};

// What two cells share (b == -1: the cell's edge on the outside).
struct MazeWall {
  int a = -1;
  int b = -1;
  std::vector<sim::Segment> segments;
  bool open = false;  // carved: a passage between a and b
};

struct Maze {
  MazeConfig config;
  std::vector<MazeCell> cells;
  std::vector<MazeWall> walls;
};

// The cells and walls of the style, uncarved.
Maze mazeLayout(const MazeConfig& config);
// Opens the walls of a random spanning tree of the cells (depth-first search
// from cell 0, the neighbour drawn from the seed's generator).
void carveMaze(Maze& maze);
// Both: checkMazeConfig, mazeLayout, carveMaze.
Maze generateMaze(const MazeConfig& config);

}  // namespace lookout::scenarios
