#include "lookout/experiments/sweep_spec.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include <yaml-cpp/yaml.h>

#include "lookout/planner/profiles.hpp"
#include "lookout/scenarios/yaml_fields.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/yaml_problem.hpp"

namespace lookout::experiments {

namespace {

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::uint64_t parseSeed(const std::string& text, const std::string& where) {
  const std::string t = trim(text);
  if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos || t.size() > 19) {
    throw sim::InputError(where, 0, "seeds", "'" + text + "' is not a seed (a whole number, 0 to 10^19)");
  }
  return std::stoull(t);
}

// Splits at commas outside brackets and braces.
std::vector<std::string> splitTopLevel(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  int depth = 0;
  for (char c : text) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      parts.push_back(trim(part));
      part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(trim(part));
  return parts;
}

}  // namespace

std::vector<std::uint64_t> parseSeeds(const std::string& text, const std::string& where) {
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  for (const auto& item : splitTopLevel(text)) {
    const size_t dash = item.find('-');
    std::uint64_t first = 0, last = 0;
    if (dash == std::string::npos) {
      first = last = parseSeed(item, where);
    } else {
      first = parseSeed(item.substr(0, dash), where);
      last = parseSeed(item.substr(dash + 1), where);
      if (last < first) throw sim::InputError(where, 0, "seeds", "the range '" + item + "' runs backwards");
      if (last - first >= 100000) throw sim::InputError(where, 0, "seeds", "the range '" + item + "' has more than 100000 seeds");
    }
    for (std::uint64_t s = first;; ++s) {
      if (!seen.insert(s).second) throw sim::InputError(where, 0, "seeds", "seed " + std::to_string(s) + " is given twice");
      seeds.push_back(s);
      if (s == last) break;
    }
  }
  return seeds;
}

std::vector<std::string> parseList(const std::string& text, const std::string& where) {
  std::vector<std::string> items = splitTopLevel(text);
  for (const auto& item : items) {
    if (item.empty()) throw sim::InputError(where, 0, "", "'" + text + "' has an empty item");
  }
  return items;
}

GridAxis parseGridAxis(const std::string& text) {
  const size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) {
    throw sim::InputError("--grid", 0, text, "expected KEY=V1,V2,..., like planner.teb.invisible_human.weight=0,2,10");
  }
  GridAxis axis;
  axis.key = trim(text.substr(0, equals));
  axis.values = parseList(text.substr(equals + 1), "--grid");
  axis.file = "--grid";
  return axis;
}

SweepSpec readSweepFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw sim::InputError(path, 0, "", "no such sweep file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw sim::InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + sim::yamlProblem(e));
  }
  scenarios::FieldReader f(root, path, "");
  SweepSpec spec;
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  f.require("scenarios");
  const YAML::Node list = f.node("scenarios");
  if (!list.IsSequence() || list.size() == 0) f.failAt(list, "scenarios", "expected a list of scenario files");
  for (const auto& item : list) {
    if (!item.IsScalar()) f.failAt(item, "scenarios", "expected a scenario file name");
    const std::filesystem::path file(item.Scalar());
    spec.scenarios.push_back((file.is_absolute() ? file : base / file).lexically_normal().string());
  }
  if (f.has("planners")) {
    const YAML::Node planners = f.node("planners");
    if (!planners.IsSequence()) f.failAt(planners, "planners", "expected a list of planner profiles");
    for (const auto& item : planners) {
      if (!item.IsScalar()) f.failAt(item, "planners", "expected a profile name");
      spec.profiles.push_back(item.Scalar());
    }
  }
  if (f.has("seeds")) {
    const YAML::Node seeds = f.node("seeds");
    std::string text;
    if (seeds.IsScalar()) {
      text = seeds.Scalar();
    } else if (seeds.IsSequence()) {
      for (const auto& item : seeds) {
        if (!item.IsScalar()) f.failAt(item, "seeds", "expected a seed");
        text += (text.empty() ? "" : ",") + item.Scalar();
      }
    } else {
      f.failAt(seeds, "seeds", "expected seeds: 1-20, [1, 2, 3] or \"1-5,9\"");
    }
    try {
      spec.seeds = parseSeeds(text, path);
    } catch (const sim::InputError& e) {
      f.failAt(seeds, "seeds", e.rule());
    }
  } else {
    spec.seeds = {1};
  }
  if (f.has("grid")) {
    const YAML::Node grid = f.node("grid");
    if (!grid.IsMap()) f.failAt(grid, "grid", "expected a mapping of dotted keys to lists of values");
    scenarios::checkKeys(grid, path, "grid");
    for (auto it = grid.begin(); it != grid.end(); ++it) {
      GridAxis axis;
      axis.key = scenarios::keyName(it->first, path, "grid");
      axis.file = path;
      axis.line = scenarios::lineOf(it->first);
      const YAML::Node values = it->second;
      if (!values.IsSequence() || values.size() == 0) {
        f.failAt(values, "grid." + axis.key, "expected a non-empty list of values");
      }
      for (const auto& v : values) {
        YAML::Emitter out;
        out << YAML::Flow << v;
        axis.values.push_back(out.c_str());
      }
      spec.grid.push_back(axis);
    }
  }
  f.boolean("canonical", spec.canonical);
  f.finish();
  try {
    checkSpec(spec, path);
  } catch (const sim::InputError& e) {
    // The spec's rules know the key; the file knows its line.
    if (e.line() == 0 && root.IsMap() && root[e.key()].IsDefined()) {
      throw sim::InputError(path, scenarios::lineOf(root[e.key()]), e.key(), e.rule());
    }
    throw;
  }
  return spec;
}

void checkSpec(const SweepSpec& spec, const std::string& where) {
  if (spec.scenarios.empty()) throw sim::InputError(where, 0, "scenarios", "a sweep needs at least one scenario");
  if (spec.seeds.empty()) throw sim::InputError(where, 0, "seeds", "a sweep needs at least one seed");
  std::set<std::string> seen;
  for (const auto& s : spec.scenarios) {
    const std::string key = std::filesystem::path(s).lexically_normal().string();
    if (!seen.insert(key).second) throw sim::InputError(where, 0, "scenarios", s + " is given twice");
  }
  seen.clear();
  for (const auto& p : spec.profiles) {
    if (!planner::isPlannerProfile(p)) throw sim::InputError(where, 0, "planners", planner::unknownPlannerProfileRule(p));
    if (!seen.insert(p).second) throw sim::InputError(where, 0, "planners", p + " is given twice");
  }
  seen.clear();
  for (const auto& axis : spec.grid) {
    if (!seen.insert(axis.key).second) throw sim::InputError(axis.file, axis.line, axis.key, "this grid key is given twice");
    std::set<std::string> values;
    for (const auto& v : axis.values) {
      if (!values.insert(v).second) throw sim::InputError(axis.file, axis.line, axis.key, "the value " + v + " is given twice");
    }
  }
}

}  // namespace lookout::experiments
