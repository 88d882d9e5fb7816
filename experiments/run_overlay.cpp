// Several runs on one map (see run_overlay.hpp).

#include "lookout/experiments/run_overlay.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lookout/render/figure_file.hpp"
#include "lookout/render/runs_plot.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::experiments {

namespace fs = std::filesystem;

namespace {

// The robot's positions from log.csv's x and y columns.
std::vector<sim::Vec2> readPath(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw sim::InputError(file.string(), 0, "", "no log.csv in this run folder (is it a `lookout run` --out?)");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');) header.push_back(name);
  int x = -1, y = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "x") x = static_cast<int>(i);
    if (header[i] == "y") y = static_cast<int>(i);
  }
  if (x < 0 || y < 0) throw sim::InputError(file.string(), 1, "x, y", "log.csv's header has no x and y columns");
  std::vector<sim::Vec2> path;
  for (int row = 2; std::getline(in, line); ++row) {
    std::vector<std::string> cells;
    std::stringstream values(line);
    for (std::string cell; std::getline(values, cell, ',');) cells.push_back(cell);
    try {
      if (static_cast<int>(cells.size()) <= std::max(x, y)) throw std::invalid_argument("short row");
      const sim::Vec2 p(std::stod(cells[x]), std::stod(cells[y]));
      if (!p.allFinite()) throw std::invalid_argument("not finite");
      path.push_back(p);
    } catch (const std::exception&) {
      throw sim::InputError(file.string(), row, "x, y", "not a number in the x or y column");
    }
  }
  if (path.empty()) throw sim::InputError(file.string(), 0, "", "log.csv has no rows: the run recorded no step");
  return path;
}

// "planner seed N" from summary.json; the scenario's name it records must
// be the one whose map is drawn.
std::string runLabel(const fs::path& file, const std::string& scenario_name, const std::string& scenario_file) {
  std::ifstream in(file);
  if (!in) throw sim::InputError(file.string(), 0, "", "no summary.json in this run folder (did the run finish?)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    const nlohmann::json j = nlohmann::json::parse(text.str());
    const std::string ran = j.value("scenario", scenario_name);
    if (ran != scenario_name) {
      throw sim::InputError(file.string(), 0, "scenario",
                            "this run is of scenario '" + ran + "', not '" + scenario_name + "' of " + scenario_file +
                                ": runs can only be overlaid on the map they ran on");
    }
    std::string label = j.value("planner", std::string("run"));
    if (j.contains("seed") && j["seed"].is_number()) label += " seed " + std::to_string(j["seed"].get<std::uint64_t>());
    return label;
  } catch (const sim::InputError&) {
    throw;
  } catch (const nlohmann::json::exception& e) {
    throw sim::InputError(file.string(), 0, "", std::string("not a summary.json Lookout wrote: ") + e.what());
  }
}

bool sameMap(const scenarios::StaticMap& a, const scenarios::StaticMap& b) {
  const auto& ga = a.grid;
  const auto& gb = b.grid;
  return ga.width() == gb.width() && ga.height() == gb.height() && ga.resolution() == gb.resolution() &&
         ga.origin() == gb.origin() && ga.cells() == gb.cells();
}

}  // namespace

std::string writeRunOverlay(const RunOverlayOptions& options) {
  (void)render::figureFormatOf(options.out, "--out");  // before any reading
  if (options.run_dirs.empty()) throw sim::InputError("lookout plot", 0, "RUN_DIR", "give at least one run folder");
  render::RunsPlot plot;
  std::vector<scenarios::StaticMap> maps;
  std::vector<std::string> scenario_names;
  for (const auto& dir : options.run_dirs) {
    if (!fs::is_directory(dir)) throw sim::InputError(dir, 0, "RUN_DIR", "not a folder");
    const fs::path resolved = fs::path(dir) / "scenario.resolved.yaml";
    std::string scenario_file = fs::exists(resolved) ? resolved.string() : options.scenario;
    if (scenario_file.empty()) {
      throw sim::InputError(dir, 0, "--scenario",
                            "this run folder has no scenario.resolved.yaml: give the scenario it ran with --scenario");
    }
    const scenarios::Scenario scenario = scenarios::loadScenario(scenario_file);
    maps.push_back(scenarios::buildStaticMap(scenario));
    if (!sameMap(maps.front(), maps.back())) {
      throw sim::InputError(dir, 0, "RUN_DIR",
                            "this run's map (from " + scenario_file + ") differs from that of " +
                                options.run_dirs.front() + ": runs can only be overlaid on the same map");
    }
    std::vector<sim::Vec2> path = readPath(fs::path(dir) / "log.csv");
    render::RunPath run{runLabel(fs::path(dir) / "summary.json", scenario.name, scenario_file), std::move(path),
                        scenario.robot.goal.position()};
    plot.runs.push_back(std::move(run));
    scenario_names.push_back(scenario.name);
  }
  plot.grid = &maps.front().grid;
  plot.walls = maps.front().wall_polygons;
  plot.title = "robot paths: " + scenario_names.front();
  render::writeRunsPlot(plot, options.out);
  return options.out;
}

}  // namespace lookout::experiments
