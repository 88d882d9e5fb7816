#include "lookout/experiments/sweep_tables.hpp"

#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

namespace lookout::experiments {

namespace {

using nlohmann::ordered_json;

// The metrics table.md shows, with their headings.
const std::vector<std::pair<std::string, std::string>> kHeadline = {
    {"min_human_distance_m", "min human distance (m)"},
    {"min_human_clearance_m", "min clearance (m)"},
    {"min_time_to_collision_s", "min time to collision (s)"},
    {"time_to_goal_s", "time to goal (s)"},
    {"path_length_m", "path length (m)"},
};

std::string fixed(double value) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.3f", value);
  return text;
}

std::string percent(double rate) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.0f %%", 100.0 * rate);
  return text;
}

std::string optionalText(const std::optional<double>& value) { return value ? numberText(*value) : ""; }

ordered_json optionalJson(const std::optional<double>& value) {
  return value ? ordered_json(*value) : ordered_json(nullptr);
}

}  // namespace

const SampleStats* GroupStats::find(const std::string& metric) const {
  for (const auto& m : metrics) {
    if (m.metric == metric) return &m.stats;
  }
  return nullptr;
}

std::vector<GroupStats> groupStats(const std::vector<RunResult>& results) {
  const std::vector<std::string> order = metricOrder(results);
  std::vector<GroupStats> groups;
  std::map<std::tuple<int, int, std::string>, std::vector<const RunResult*>> members;
  for (const auto& r : results) {
    const auto key = std::make_tuple(r.key.scenario, r.key.point, r.key.profile);
    if (members.find(key) == members.end()) {
      GroupStats g;
      g.scenario = r.key.scenario;
      g.point = r.key.point;
      g.profile = r.key.profile;
      groups.push_back(g);
    }
    members[key].push_back(&r);
  }
  for (auto& g : groups) {
    const auto& runs = members[std::make_tuple(g.scenario, g.point, g.profile)];
    int successes = 0, collisions = 0, time_limits = 0;
    for (const RunResult* r : runs) {
      if (r->failed) ++g.failed;
      if (!r->complete) {
        if (!r->failed) ++g.missing;
        continue;
      }
      ++g.runs;
      if (r->metric("reached_goal").value_or(0.0) > 0.5) ++successes;
      if (r->metric("collisions_human").value_or(0.0) + r->metric("collisions_static").value_or(0.0) > 0) ++collisions;
      if (r->end_reason == "time_limit") ++time_limits;
    }
    if (g.runs > 0) {
      g.success_rate = static_cast<double>(successes) / g.runs;
      g.collision_rate = static_cast<double>(collisions) / g.runs;
      g.time_limit_rate = static_cast<double>(time_limits) / g.runs;
    }
    for (const auto& name : order) {
      if (isWallClock(name) || name == "reached_goal") continue;
      std::vector<double> values;
      for (const RunResult* r : runs) {
        if (!r->complete) continue;
        if (const auto v = r->metric(name)) values.push_back(*v);
      }
      g.metrics.push_back({name, sampleStats(values)});
    }
  }
  return groups;
}

std::string tableMarkdown(const SweepPlan& plan, const std::vector<GroupStats>& groups) {
  const std::vector<GridPoint> points = plan.points();
  std::string out = "# Sweep results\n\nMean ± standard deviation over the runs of each row; the 95 % confidence "
                    "interval of the mean in brackets. Seeds: " +
                    std::to_string(plan.seeds.size()) + (plan.canonical ? " (canonical runs: no variation)" : "") +
                    ". Every metric, with n, sd, CI, min and max: table.csv, table.json.\n";
  int scenario = -1;
  for (const auto& g : groups) {
    if (g.scenario != scenario) {
      scenario = g.scenario;
      out += "\n## " + plan.scenarios[scenario].name + "\n\n| profile |";
      for (const auto& axis : plan.grid) out += " " + axis.key + " |";
      out += " runs | success | collision | time limit |";
      for (const auto& [metric, heading] : kHeadline) out += " " + heading + " |";
      out += "\n| --- |";
      for (size_t i = 0; i < plan.grid.size(); ++i) out += " --- |";
      out += " ---: | ---: | ---: | ---: |";
      for (size_t i = 0; i < kHeadline.size(); ++i) out += " ---: |";
      out += "\n";
    }
    out += "| " + g.profile + " |";
    for (const auto& [key, value] : points[g.point]) out += " " + value + " |";
    std::string runs = std::to_string(g.runs);
    if (g.failed > 0) runs += " (" + std::to_string(g.failed) + " failed)";
    if (g.missing > 0) runs += " (" + std::to_string(g.missing) + " missing)";
    out += " " + runs + " | " + percent(g.success_rate) + " | " + percent(g.collision_rate) + " | " +
           percent(g.time_limit_rate) + " |";
    for (const auto& [metric, heading] : kHeadline) {
      const SampleStats* s = g.find(metric);
      if (s == nullptr || s->n == 0) {
        out += " – |";
        continue;
      }
      std::string cell = fixed(s->mean);
      if (s->sd) cell += " ± " + fixed(*s->sd) + " [" + fixed(*s->ci95_low) + ", " + fixed(*s->ci95_high) + "]";
      if (s->n != g.runs) cell += " (n=" + std::to_string(s->n) + ")";
      out += " " + cell + " |";
    }
    out += "\n";
  }
  return out;
}

std::string tableCsv(const SweepPlan& plan, const std::vector<GroupStats>& groups) {
  const std::vector<GridPoint> points = plan.points();
  std::string out = "scenario";
  for (const auto& axis : plan.grid) out += "," + axis.key;
  out += ",profile,runs,failed,missing,success_rate,collision_rate,time_limit_rate";
  if (!groups.empty()) {
    for (const auto& m : groups.front().metrics) {
      for (const char* part : {"n", "mean", "sd", "ci95_low", "ci95_high", "min", "max"}) {
        out += "," + m.metric + "_" + part;
      }
    }
  }
  out += "\n";
  for (const auto& g : groups) {
    out += plan.scenarios[g.scenario].name;
    for (const auto& [key, value] : points[g.point]) out += "," + value;
    out += "," + g.profile + "," + std::to_string(g.runs) + "," + std::to_string(g.failed) + "," +
           std::to_string(g.missing) + "," + numberText(g.success_rate) + "," + numberText(g.collision_rate) + "," +
           numberText(g.time_limit_rate);
    for (const auto& m : g.metrics) {
      const SampleStats& s = m.stats;
      out += "," + std::to_string(s.n);
      if (s.n == 0) {
        out += ",,,,,,";
        continue;
      }
      out += "," + numberText(s.mean) + "," + optionalText(s.sd) + "," + optionalText(s.ci95_low) + "," +
             optionalText(s.ci95_high) + "," + numberText(s.min) + "," + numberText(s.max);
    }
    out += "\n";
  }
  return out;
}

std::string tableJson(const SweepPlan& plan, const std::vector<GroupStats>& groups) {
  const std::vector<GridPoint> points = plan.points();
  ordered_json rows = ordered_json::array();
  for (const auto& g : groups) {
    ordered_json row;
    row["scenario"] = plan.scenarios[g.scenario].name;
    ordered_json grid = ordered_json::object();
    for (const auto& [key, value] : points[g.point]) grid[key] = value;
    row["grid"] = grid;
    row["profile"] = g.profile;
    row["runs"] = g.runs;
    row["failed"] = g.failed;
    row["missing"] = g.missing;
    row["success_rate"] = g.success_rate;
    row["collision_rate"] = g.collision_rate;
    row["time_limit_rate"] = g.time_limit_rate;
    ordered_json metrics = ordered_json::object();
    for (const auto& m : g.metrics) {
      const SampleStats& s = m.stats;
      ordered_json stats;
      stats["n"] = s.n;
      stats["mean"] = s.n > 0 ? ordered_json(s.mean) : ordered_json(nullptr);
      stats["sd"] = optionalJson(s.sd);
      stats["ci95"] = s.ci95_low ? ordered_json::array({*s.ci95_low, *s.ci95_high}) : ordered_json(nullptr);
      stats["min"] = s.n > 0 ? ordered_json(s.min) : ordered_json(nullptr);
      stats["max"] = s.n > 0 ? ordered_json(s.max) : ordered_json(nullptr);
      metrics[m.metric] = stats;
    }
    row["metrics"] = metrics;
    rows.push_back(row);
  }
  ordered_json j;
  j["seeds"] = plan.seeds;
  j["canonical"] = plan.canonical;
  j["groups"] = rows;
  return j.dump(2) + "\n";
}

}  // namespace lookout::experiments
