// The spanning tree: a depth-first search (recursive backtracker, with an
// explicit stack) from cell 0 that steps to an unvisited neighbour drawn
// from the seed's generator and opens the wall between. Long corridors with
// few branches, like the paper's mazes.

#include <algorithm>

#include "lookout/scenarios/maze/maze.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::scenarios {

const sim::NameTable<MazeStyle>& mazeStyleNames() {
  static const sim::NameTable<MazeStyle> table{{MazeStyle::Rectangular, "rectangular"},
                                               {MazeStyle::Hexagonal, "hexagonal"},
                                               {MazeStyle::Honeycomb, "honeycomb"},
                                               {MazeStyle::Circular, "circular"}};
  return table;
}

void checkMazeConfig(const MazeConfig& c) {
  auto refuse = [](const char* key, const std::string& rule) { throw sim::InputError("lookout maze", 0, key, rule); };
  const bool rectangular = c.style == MazeStyle::Rectangular;
  if (rectangular && (c.width < 1 || c.width > 200)) refuse("--width", "must be 1 to 200 cells");
  if (rectangular && (c.height < 1 || c.height > 200)) refuse("--height", "must be 1 to 200 cells");
  if (!rectangular && (c.size < (c.style == MazeStyle::Circular ? 2 : 1) || c.size > 60)) {
    refuse("--size", c.style == MazeStyle::Circular ? "must be 2 to 60 rings" : "must be 1 to 60 cells");
  }
  if (!(c.resolution >= 0.005 && c.resolution <= 0.5)) refuse("--resolution", "must be 0.005 to 0.5 m per pixel");
  if (!(c.wall_thickness >= 2.0 * c.resolution)) refuse("--wall", "must be at least two pixels (2 x --resolution)");
  if (!(c.cell_size - c.wall_thickness >= 0.8)) {
    refuse("--cell", "must leave at least 0.8 m of corridor (cell size - wall thickness)");
  }
  if (!(c.cell_size <= 20.0)) refuse("--cell", "must be at most 20 m");
}

void carveMaze(Maze& maze) {
  const int n = static_cast<int>(maze.cells.size());
  std::vector<std::vector<int>> walls_of(n);  // per cell, its inner walls
  for (int w = 0; w < static_cast<int>(maze.walls.size()); ++w) {
    const MazeWall& wall = maze.walls[w];
    if (wall.b < 0) continue;
    walls_of[wall.a].push_back(w);
    walls_of[wall.b].push_back(w);
  }
  sim::Rng rng(maze.config.seed);
  std::vector<bool> visited(n, false);
  std::vector<int> stack{0};
  visited[0] = true;
  while (!stack.empty()) {
    const int cell = stack.back();
    std::vector<int> choices;
    for (int w : walls_of[cell]) {
      const int other = maze.walls[w].a == cell ? maze.walls[w].b : maze.walls[w].a;
      if (!visited[other]) choices.push_back(w);
    }
    if (choices.empty()) {
      stack.pop_back();
      continue;
    }
    const int w = choices[rng.below(choices.size())];
    maze.walls[w].open = true;
    const int next = maze.walls[w].a == cell ? maze.walls[w].b : maze.walls[w].a;
    visited[next] = true;
    stack.push_back(next);
  }
}

Maze generateMaze(const MazeConfig& config) {
  checkMazeConfig(config);
  Maze maze = mazeLayout(config);
  carveMaze(maze);
  return maze;
}

}  // namespace lookout::scenarios
