#include "lookout/apps/maze_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "lookout/scenarios/maze/maze.hpp"
#include "lookout/scenarios/maze/maze_map.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::apps {

namespace {

struct MazeOptions {
  std::string style = "rectangular";
  scenarios::MazeConfig config;
  std::string out;
};

int runMaze(MazeOptions options) {
  const auto style = scenarios::mazeStyleNames().find(options.style);
  if (!style) {
    throw sim::InputError("lookout maze", 0, "--style",
                          "must be rectangular, hexagonal, honeycomb or circular, got '" + options.style + "'");
  }
  options.config.style = *style;
  const scenarios::Maze maze = scenarios::generateMaze(options.config);
  scenarios::writeMazeMap(maze, options.out);
  std::printf("%s: %s maze, %zu cells\n", options.out.c_str(), options.style.c_str(), maze.cells.size());
  return 0;
}

}  // namespace

void addMazeCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<MazeOptions>();
  scenarios::MazeConfig& c = options->config;
  CLI::App* command = app.add_subcommand(
      "maze", "A random maze (rectangular, hexagonal, honeycomb or circular) as a ROS map: FILE.yaml and FILE.pgm.");
  command->add_option("--style", options->style, "rectangular, hexagonal (triangle cells), honeycomb (hexagon cells), circular")
      ->capture_default_str();
  command->add_option("--width", c.width, "Cells across (rectangular)")->capture_default_str();
  command->add_option("--height", c.height, "Cells up (rectangular)")->capture_default_str();
  command->add_option("--size", c.size, "Hexagon side in cells (hexagonal, honeycomb) or rings (circular)")
      ->capture_default_str();
  command->add_option("--cell", c.cell_size, "Metres between neighbouring cells' centres (the paper: 1.5)")
      ->capture_default_str();
  command->add_option("--wall", c.wall_thickness, "Wall thickness (m)")->capture_default_str();
  command->add_option("--resolution", c.resolution, "Metres per pixel")->capture_default_str();
  command->add_option("--seed", c.seed, "Seed of the carving: the same seed gives the same bytes")->capture_default_str();
  command->add_option("--out", options->out, "The map's YAML file (the PGM is written beside it)")->required();
  command->callback([options, &action] { action = [options] { return runMaze(*options); }; });
}

}  // namespace lookout::apps
