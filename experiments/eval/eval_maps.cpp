#include "lookout/experiments/eval/eval_maps.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lookout/scenarios/maze/maze_map.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::experiments {

std::vector<EvalMap> evalMaps(const std::vector<std::string>& files, const MazeSet& mazes, const std::string& out_dir) {
  std::vector<EvalMap> maps;
  for (const std::string& file : files) maps.push_back({std::filesystem::path(file).stem().string(), file, file, {}});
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
      maps.push_back({"maze_" + style, path, "mazes/" + name, {}});
    }
  }
  return maps;
}

void readPoseAreas(const std::string& path, std::vector<EvalMap>& maps) {
  std::ifstream in(path);
  if (!in) throw sim::InputError(path, 0, "--areas", "cannot open the areas file");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::stringstream fields(line);
    std::string name, value;
    std::getline(fields, name, ',');
    double v[4];
    int read = 0;
    for (; read < 4 && std::getline(fields, value, ','); ++read) {
      char* end = nullptr;
      v[read] = std::strtod(value.c_str(), &end);
      if (end == value.c_str() || !std::isfinite(v[read])) break;
    }
    if (read != 4 || std::getline(fields, value, ',')) {
      throw sim::InputError(path, number, "area", "expects MAP,x0,y0,x1,y1 (a map's name and four numbers), got '" + line + "'");
    }
    if (!(v[2] > v[0] && v[3] > v[1])) throw sim::InputError(path, number, "area", "needs x1 > x0 and y1 > y0");
    bool named = false;
    for (EvalMap& map : maps) {
      if (std::filesystem::path(map.path).stem().string() == name || "maze_" + std::filesystem::path(map.path).stem().string() == name) {
        map.areas.push_back({v[0], v[1], v[2], v[3]});
        named = true;
      }
    }
    if (!named) throw sim::InputError(path, number, "area", "names no map of the evaluation: '" + name + "'");
  }
}

std::vector<sim::Pose2> samplePoses(const sim::DistanceField& field, int count, std::uint64_t seed,
                                    const std::string& map_path, double robot_radius,
                                    const std::vector<PoseArea>& areas) {
  const sim::OccupancyGrid& grid = field.grid();
  std::vector<sim::CellIndex> free;
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      if (grid.blocked(cx, cy) || field.cellDistance(cx, cy) < robot_radius + grid.resolution()) continue;
      bool inside = areas.empty();
      for (const PoseArea& a : areas) inside = inside || a.contains(grid.cellCenter(cx, cy));
      if (inside) free.emplace_back(cx, cy);
    }
  }
  if (free.empty()) {
    throw sim::InputError(map_path, 0, areas.empty() ? "--poses" : "--areas",
                          "no free cell where the robot (0.34 m) fits" + std::string(areas.empty() ? "" : " in the areas"));
  }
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
