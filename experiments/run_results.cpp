#include "lookout/experiments/run_results.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lookout/sim/input_error.hpp"

namespace lookout::experiments {

namespace fs = std::filesystem;

namespace {

// The keys of summary.json that are not numbers of the run.
const std::set<std::string> kLabels = {"scenario", "planner", "seed", "canonical", "end_reason", "humans",
                                       "schema_version", "lookout_version", "git_commit", "scenario_hash", "files"};

const std::vector<std::string> kKnownOrder = {
    "reached_goal", "time_to_goal_s", "path_length_m", "min_human_distance_m", "min_human_clearance_m",
    "collisions_human", "collisions_static", "contacts_human_wall", "contacts_human_human", "mean_speed",
    "max_speed", "time_fraction_clearance_under_0_45m", "time_fraction_clearance_under_1_2m",
    "min_first_seen_distance_m", "time_fraction_pass_through", "steps",
    "sim_time_s", "planner_failures", "wall_time_s", "planner_ms_median", "planner_ms_p99",
    // schema 2 (issue 14), in summary.json's order
    "min_time_to_collision_s", "min_first_seen_time_to_collision_s", "min_first_sees_robot_distance_m",
    "min_first_sees_robot_time_to_collision_s", "min_time_first_seen_to_closest_s", "avg_closest_human_distance_m",
    "max_closest_human_distance_m", "time_fraction_intimate", "time_fraction_personal", "time_fraction_social",
    "intimate_space_intrusions", "personal_space_intrusions", "social_space_intrusions",
    "robot_on_person_collisions", "person_on_robot_collisions", "robot_on_person_contact_steps",
    "person_on_robot_contact_steps", "shortest_path_length_m", "path_length_ratio",
    "cumulative_heading_change_rad", "path_irregularity_rad_m", "mean_acceleration_m_s2", "mean_jerk_m_s3",
    "time_not_moving_s", "final_distance_to_goal_m", "social_force_on_humans_m_s", "social_work_on_humans_j_kg"};

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return quoted + "\"";
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void readSummary(const fs::path& path, RunResult& result) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(readAll(path));
  } catch (const std::exception& e) {
    throw sim::InputError(path.string(), 0, "", std::string("not a summary.json Lookout wrote: ") + e.what());
  }
  result.complete = true;
  result.end_reason = j.value("end_reason", "");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (kLabels.count(it.key())) continue;
    const auto& v = it.value();
    if (v.is_boolean()) {
      result.metrics.emplace_back(it.key(), v.get<bool>() ? 1.0 : 0.0);
    } else if (v.is_number()) {
      result.metrics.emplace_back(it.key(), v.get<double>());
    } else if (v.is_null()) {
      result.metrics.emplace_back(it.key(), std::nullopt);
    }
  }
}

}  // namespace

std::optional<double> RunResult::metric(const std::string& name) const {
  for (const auto& [key, value] : metrics) {
    if (key == name) return value;
  }
  return std::nullopt;
}

std::vector<RunResult> readResults(const SweepPlan& plan, const std::string& dir) {
  std::vector<RunResult> results;
  for (const auto& key : plan.runs()) {
    RunResult result;
    result.key = key;
    const fs::path folder = fs::path(dir) / runFolder(plan, key);
    if (fs::exists(folder / "summary.json")) {
      readSummary(folder / "summary.json", result);
    } else if (fs::exists(folder / "error.txt")) {
      result.failed = true;
      result.error = readAll(folder / "error.txt");
      while (!result.error.empty() && result.error.back() == '\n') result.error.pop_back();
    }
    results.push_back(std::move(result));
  }
  return results;
}

bool isWallClock(const std::string& metric) {
  const auto ends = [&](const std::string& tail) {
    return metric.size() >= tail.size() && metric.compare(metric.size() - tail.size(), tail.size(), tail) == 0;
  };
  return metric == "wall_time_s" || ends("_ms") || ends("_wall_s") || metric.find("_ms_") != std::string::npos;
}

std::vector<std::string> metricOrder(const std::vector<RunResult>& results) {
  std::set<std::string> present;
  for (const auto& r : results) {
    for (const auto& m : r.metrics) present.insert(m.first);
  }
  std::vector<std::string> order;
  for (const auto& name : kKnownOrder) {
    if (present.erase(name)) order.push_back(name);
  }
  order.insert(order.end(), present.begin(), present.end());  // std::set: by name
  return order;
}

std::string numberText(double value) {
  // Whole numbers (counts, flags) without a fraction: "146", not "146.0".
  if (std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15) {
    return std::to_string(static_cast<long long>(value));
  }
  return nlohmann::json(value).dump();
}

std::string runsCsv(const SweepPlan& plan, const std::vector<RunResult>& results) {
  const std::vector<std::string> metrics = metricOrder(results);
  const std::vector<GridPoint> points = plan.points();
  std::string out = "run,scenario";
  for (const auto& axis : plan.grid) out += "," + csvField(axis.key);
  out += ",profile,seed,status,end_reason";
  for (const auto& m : metrics) out += "," + m;
  out += ",error\n";
  for (const auto& r : results) {
    out += std::to_string(r.key.index) + "," + csvField(plan.scenarios[r.key.scenario].name);
    for (const auto& [key, value] : points[r.key.point]) out += "," + csvField(value);
    out += "," + csvField(r.key.profile) + "," + std::to_string(r.key.seed);
    out += r.complete ? ",ok," : r.failed ? ",failed," : ",missing,";
    out += csvField(r.end_reason);
    for (const auto& m : metrics) {
      const std::optional<double> v = r.metric(m);
      out += "," + (v ? numberText(*v) : std::string());
    }
    out += "," + csvField(r.error) + "\n";
  }
  return out;
}

}  // namespace lookout::experiments
