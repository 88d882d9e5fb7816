#include "lookout/apps/eval_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "lookout/experiments/eval/eval_pictures.hpp"
#include "lookout/experiments/eval/eval_run.hpp"
#include "lookout/experiments/eval/eval_tables.hpp"
#include "lookout/scenarios/maze/maze.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/ros_map.hpp"
#include "lookout/sim/text_file.hpp"

namespace lookout::apps {

namespace {

enum class Table { Detection, Passages };

struct EvalOptions {
  std::vector<std::string> maps;
  int mazes = 0;
  int maze_size = 6;
  int poses = 100;
  std::uint64_t seed = 1;
  int pictures = 25;
  std::string areas;
  std::string placement = "gap_line";
  std::string passage_rule;  // empty: the detector's default
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out;
};

void writeTables(const std::string& out, const std::string& stem, const std::string& md, const std::string& csv,
                 const std::string& json) {
  const std::filesystem::path dir(out);
  sim::writeTextFile((dir / (stem + ".md")).string(), md);
  sim::writeTextFile((dir / (stem + ".csv")).string(), csv);
  sim::writeTextFile((dir / (stem + ".json")).string(), json);
}

int runEvalCommand(const EvalOptions& o, Table table) {
  if (o.poses < 1 || o.poses > 1000000) throw sim::InputError("lookout eval", 0, "--poses", "must be 1 to 1000000");
  if (o.jobs < 1) throw sim::InputError("lookout eval", 0, "--jobs", "must be at least 1");
  if (o.mazes < 0 || o.mazes > 1000) throw sim::InputError("lookout eval", 0, "--mazes", "must be 0 to 1000");
  if (o.maze_size < 2 || o.maze_size > 40) throw sim::InputError("lookout eval", 0, "--maze-size", "must be 2 to 40");
  if (!perception::placementNames().find(o.placement)) {
    throw sim::InputError("lookout eval", 0, "--placement", "must be gap_line or nearest_hidden, got '" + o.placement + "'");
  }
  if (!o.passage_rule.empty() && !perception::passageRuleNames().find(o.passage_rule)) {
    throw sim::InputError("lookout eval", 0, "--passage-rule", "must be paper or corners, got '" + o.passage_rule + "'");
  }
  if (o.maps.empty() && o.mazes == 0) throw sim::InputError("lookout eval", 0, "MAP", "give map files, --mazes M, or both");
  // Every map loads, and the areas file reads, before anything is written
  // (the areas are checked against the maps' names, mazes' included).
  for (const std::string& map : o.maps) sim::loadRosMap(map);
  if (!o.areas.empty()) {
    std::vector<experiments::EvalMap> names;
    for (const std::string& map : o.maps) names.push_back({"", map, map, {}});
    for (const std::string& style : scenarios::mazeStyleNames().names()) {
      for (int k = 0; k < o.mazes; ++k) names.push_back({"", style + "_" + std::to_string(k) + ".yaml", "", {}});
    }
    experiments::readPoseAreas(o.areas, names);
  }
  std::error_code error;
  std::filesystem::create_directories(o.out, error);
  if (error) throw sim::InputError(o.out, 0, "--out", "cannot create the output folder: " + error.message());

  experiments::EvalPlan plan;
  plan.maps = experiments::evalMaps(o.maps, {o.mazes, o.maze_size, o.seed}, o.out);
  if (!o.areas.empty()) experiments::readPoseAreas(o.areas, plan.maps);
  plan.poses = o.poses;
  plan.seed = o.seed;
  plan.jobs = o.jobs;
  plan.perception.invisible.placement = *perception::placementNames().find(o.placement);
  if (!o.passage_rule.empty()) plan.perception.passage.rule = *perception::passageRuleNames().find(o.passage_rule);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<experiments::PoseVerdict> verdicts = experiments::runEval(plan);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::string md;
  if (table == Table::Detection) {
    const auto rows = experiments::detectionRows(verdicts);
    md = experiments::detectionMarkdown(rows);
    writeTables(o.out, "table1", md, experiments::detectionCsv(rows), experiments::detectionJson(rows));
  } else {
    const auto rows = experiments::passageRows(verdicts);
    md = experiments::passageMarkdown(rows);
    writeTables(o.out, "table2", md, experiments::passageCsv(rows), experiments::passageJson(rows));
  }
  sim::writeTextFile((std::filesystem::path(o.out) / "poses.csv").string(), experiments::posesCsv(verdicts));
  const int drawn = o.pictures == 0 ? 0 : experiments::drawFailures(plan, verdicts, o.out, o.pictures,
                                                   table == Table::Detection ? experiments::FailureKind::Detection
                                                                             : experiments::FailureKind::Passage);
  if (drawn > 0) std::printf("%d pictures of failed poses in %s/failures\n", drawn, o.out.c_str());
  std::printf("%s\n%zu poses on %zu maps in %.2f s with %d jobs (%.0f poses/s); tables in %s\n", md.c_str(),
              verdicts.size(), plan.maps.size(), wall_s, o.jobs, verdicts.size() / std::max(wall_s, 1e-9),
              o.out.c_str());
  return 0;
}

void addTableCommand(CLI::App& eval, const char* name, const char* help, Table table, CommandAction& action) {
  auto options = std::make_shared<EvalOptions>();
  CLI::App* command = eval.add_subcommand(name, help);
  command->add_option("maps", options->maps, "ROS map_server YAML files (each its own map set)");
  command->add_option("--mazes", options->mazes, "Mazes of each style to generate and add (sets maze_<style>)")
      ->capture_default_str();
  command->add_option("--maze-size", options->maze_size,
                      "Cells a side of a rectangular maze; the other styles get size / 2 + 1 (rings, hexagon side)")
      ->capture_default_str();
  command->add_option("--poses", options->poses, "Random robot poses per map")->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the poses and the mazes")->capture_default_str();
  command->add_option("--pictures", options->pictures,
                      "Pictures of failed poses to draw into OUT/failures (the first N in pose order; -1: all)")
      ->capture_default_str();
  command->add_option("--areas", options->areas,
                      "CSV of boxes MAP,x0,y0,x1,y1 (MAP a file stem, or maze_STYLE_K): a map's poses only there");
  command->add_option("--placement", options->placement,
                      "Where a corner's invisible human goes: gap_line (the paper's Algorithm 1) or nearest_hidden")
      ->capture_default_str();
  command->add_option("--passage-rule", options->passage_rule,
                      "The passage detector's rule: paper (section III-B's triangle) or corners (Lookout's); "
                      "default: the detector's (perception.passages.rule)");
  command->add_option("--jobs", options->jobs, "Threads (over poses)")->capture_default_str();
  command->add_option("--out", options->out, "Output folder")->required();
  command->callback([options, table, &action] { action = [options, table] { return runEvalCommand(*options, table); }; });
}

}  // namespace

void addEvalCommand(CLI::App& app, CommandAction& action) {
  CLI::App* eval = app.add_subcommand("eval", "Judge the detectors against the automatic ground truth (Tables I and II).");
  eval->require_subcommand(1);
  addTableCommand(*eval, "detection",
                  "Table I: invisible humans labelled true / overlap / false, accuracy, accuracy with overlaps, recall",
                  Table::Detection, action);
  addTableCommand(*eval, "passages",
                  "Table II: the passage ahead (door / pillar / wall / none) against the detector's, with a confusion table",
                  Table::Passages, action);
}

}  // namespace lookout::apps
