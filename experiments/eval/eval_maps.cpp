#include "experiments/eval/eval_maps.hpp"

#include <filesystem>

#include "scenarios/maze/maze_map.hpp"
#include "sim/input_error.hpp"
#include "sim/rng.hpp"

namespace lookout::experiments {

std::vector<EvalMap> evalMaps(const std::vector<std::string>& files, const MazeSet& mazes, const std::string& out_dir) {
  std::vector<EvalMap> maps;
  for (const std::string& file : files) maps.push_back({std::filesystem::path(file).stem().string(), file, file});
  if (mazes.per_style <= 0) return maps;
  const std::filesystem::path folder = std::filesystem::path(out_dir) / "mazes";
  std::filesystem::create_directories(folder);
  for (const std::string& style : scenarios::mazeStyleNames().names()) {
    for (int k = 0; k < mazes.per_style; ++k) {
      scenarios::MazeConfig c;
      c.style = *scenarios::mazeStyleNames().find(style);
      c.width = c.height = mazes.size;
      c.size = c.style == scenarios::MazeStyle::Rectangular ? mazes.size : std::max(2, mazes.size / 2 + 1);
      c.seed = mazes.seed + k;
      const std::string name = style + "_" + std::to_string(k) + ".yaml";
      const std::string path = (folder / name).string();
      scenarios::writeMazeMap(scenarios::generateMaze(c), path);
      maps.push_back({"maze_" + style, path, "mazes/" + name});
    }
  }
  return maps;
}

std::vector<sim::Pose2> samplePoses(const sim::DistanceField& field, int count, std::uint64_t seed,
                                    const std::string& map_path, double robot_radius) {
  const sim::OccupancyGrid& grid = field.grid();
  std::vector<sim::CellIndex> free;
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      if (!grid.blocked(cx, cy) && field.cellDistance(cx, cy) >= robot_radius + grid.resolution()) free.emplace_back(cx, cy);
    }
  }
  if (free.empty()) throw sim::InputError(map_path, 0, "--poses", "no free cell where the robot (0.34 m) fits");
  sim::Rng rng(seed);
  std::vector<sim::Pose2> poses;
  for (int i = 0; i < count; ++i) {
    const sim::CellIndex c = free[rng.below(free.size())];
    const sim::Vec2 p = grid.origin() + grid.resolution() * sim::Vec2(c.x() + rng.uniform(), c.y() + rng.uniform());
    poses.push_back({p.x(), p.y(), rng.uniform(-sim::kPi, sim::kPi)});
  }
  return poses;
}

}  // namespace lookout::experiments
