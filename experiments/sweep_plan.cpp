#include "lookout/experiments/sweep_plan.hpp"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lookout/sim/fnv1a.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::experiments {

namespace {

using nlohmann::json;

std::string safeName(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '.' || c == '-' || c == '_' || c == '=' || c == ',' || c == '+';
    out += plain ? c : '_';
  }
  return out;
}

json planBody(const SweepPlan& plan) {
  json scenarios = json::array();
  for (const auto& s : plan.scenarios) {
    scenarios.push_back({{"name", s.name}, {"file", s.file}, {"hash", s.hash}, {"profiles", s.profiles}});
  }
  json grid = json::array();
  for (const auto& axis : plan.grid) grid.push_back({{"key", axis.key}, {"values", axis.values}});
  return {{"scenarios", scenarios}, {"grid", grid}, {"seeds", plan.seeds}, {"canonical", plan.canonical}};
}

// What must agree between two folders of the same sweep: everything but the
// scenario files' paths.
json identity(const SweepPlan& plan) {
  json body = planBody(plan);
  for (auto& s : body["scenarios"]) s.erase("file");
  return body;
}

}  // namespace

Shard parseShard(const std::string& text) {
  Shard shard;
  const size_t slash = text.find('/');
  const auto number = [&](const std::string& part) {
    if (part.empty() || part.size() > 6 || part.find_first_not_of("0123456789") != std::string::npos) {
      throw sim::InputError("--shard", 0, text, "expected K/N, like 2/8, with 1 <= K <= N");
    }
    return std::stoi(part);
  };
  if (slash == std::string::npos) number("");
  shard.index = number(text.substr(0, slash));
  shard.count = number(text.substr(slash + 1));
  if (shard.index < 1 || shard.count < 1 || shard.index > shard.count) {
    throw sim::InputError("--shard", 0, text, "expected K/N, like 2/8, with 1 <= K <= N");
  }
  return shard;
}

GridPoint SweepPlan::point(int index) const {
  GridPoint point(grid.size());
  for (size_t a = grid.size(); a-- > 0;) {
    const int count = static_cast<int>(grid[a].values.size());
    point[a] = {grid[a].key, grid[a].values[index % count]};
    index /= count;
  }
  return point;
}

std::vector<GridPoint> SweepPlan::points() const {
  size_t count = 1;
  for (const auto& axis : grid) count *= axis.values.size();
  std::vector<GridPoint> points;
  for (size_t i = 0; i < count; ++i) points.push_back(point(static_cast<int>(i)));
  return points;
}

std::vector<RunKey> SweepPlan::runs() const {
  std::vector<RunKey> runs;
  size_t point_count = 1;
  for (const auto& axis : grid) point_count *= axis.values.size();
  int index = 0;
  for (size_t s = 0; s < scenarios.size(); ++s) {
    for (size_t p = 0; p < point_count; ++p) {
      for (const auto& profile : scenarios[s].profiles) {
        for (std::uint64_t seed : seeds) {
          runs.push_back({index++, static_cast<int>(s), static_cast<int>(p), profile, seed});
        }
      }
    }
  }
  return runs;
}

std::string pointLabel(const GridPoint& point) {
  std::string label;
  for (const auto& [key, value] : point) {
    const size_t dot = key.rfind('.');
    label += (label.empty() ? "" : ",") + (dot == std::string::npos ? key : key.substr(dot + 1)) + "=" + value;
  }
  return label;
}

std::string runFolder(const SweepPlan& plan, const RunKey& run) {
  std::string folder = "runs/" + safeName(plan.scenarios[run.scenario].name) + "/" + safeName(run.profile);
  if (!plan.grid.empty()) {
    // The point's index first: two points whose labels are made safe the
    // same way stay apart.
    folder += "/p" + std::to_string(run.point) + "_" + safeName(pointLabel(plan.point(run.point)));
  }
  return folder + "/seed-" + std::to_string(run.seed);
}

std::string planJson(const SweepPlan& plan, const Shard& shard) {
  json j = {{"lookout_sweep", 1}, {"plan", planBody(plan)}, {"shard", {shard.index, shard.count}}};
  return j.dump(2) + "\n";
}

std::pair<SweepPlan, Shard> readPlanJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw sim::InputError(path, 0, "", "no sweep.json here: not the output folder of a sweep");
  try {
    const json j = json::parse(in);
    SweepPlan plan;
    const json& body = j.at("plan");
    for (const auto& s : body.at("scenarios")) {
      plan.scenarios.push_back({s.at("name").get<std::string>(), s.at("file").get<std::string>(),
                                s.at("hash").get<std::string>(), s.at("profiles").get<std::vector<std::string>>()});
    }
    for (const auto& axis : body.at("grid")) {
      plan.grid.push_back({axis.at("key").get<std::string>(), axis.at("values").get<std::vector<std::string>>()});
    }
    plan.seeds = body.at("seeds").get<std::vector<std::uint64_t>>();
    plan.canonical = body.at("canonical").get<bool>();
    Shard shard;
    shard.index = j.at("shard").at(0).get<int>();
    shard.count = j.at("shard").at(1).get<int>();
    if (shard.index < 1 || shard.count < 1 || shard.index > shard.count) throw std::runtime_error("bad shard");
    return {plan, shard};
  } catch (const std::exception& e) {
    throw sim::InputError(path, 0, "", std::string("not a sweep.json Lookout wrote: ") + e.what());
  }
}

bool samePlan(const SweepPlan& a, const SweepPlan& b) { return identity(a) == identity(b); }

std::string fileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return sim::Fnv1a().add(bytes.str()).hex();
}

}  // namespace lookout::experiments
