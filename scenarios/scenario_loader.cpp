#include "lookout/scenarios/scenario_loader.hpp"

#include <filesystem>
#include <fstream>

#include "lookout/scenarios/scenario_fields.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/ros_map.hpp"
#include "lookout/sim/yaml_problem.hpp"

namespace lookout::scenarios {

namespace {

YAML::Node loadRoot(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw sim::InputError(path, 0, "", "no such scenario file");
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw sim::InputError(path, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "not valid YAML: " + sim::yamlProblem(e));
  }
}

Scenario parseScenario(const YAML::Node& root, const std::string& path) {
  if (!root.IsMap()) {
    throw sim::InputError(path, lineOf(root), "", "a scenario file is a mapping with map, robot, humans, ...");
  }

  Scenario scenario;
  scenario.path = path;
  scenario.name = std::filesystem::path(path).stem().string();
  FieldReader top(root, path, "");
  top.text("name", scenario.name);
  top.text("description", scenario.description);
  top.require("map");
  top.require("robot");
  readMap(top.node("map"), path, scenario);
  readRobot(top.node("robot"), path, scenario);
  readHumans(top.node("humans"), path, scenario);
  readPerception(top.node("perception"), path, scenario);
  readPlanner(top.node("planner"), path, scenario);
  readSimulation(top.node("simulation"), path, scenario);
  readRender(top.node("render"), path, scenario);
  readVariation(top.node("variation"), path, scenario);
  top.finish();
  return scenario;
}

[[noreturn]] void overrideFails(const Override& o, const std::string& path, const std::string& rule) {
  throw sim::InputError(o.file, o.line, o.key, rule + " (overriding " + path + ")");
}

// Walks the dotted key down from the root, making the mappings it lacks,
// and sets the last key to the value.
void applyOverride(YAML::Node root, const Override& o, const std::string& path) {
  std::vector<std::string> parts;
  std::string part;
  for (char c : o.key + ".") {
    if (c != '.') {
      part += c;
      continue;
    }
    if (part.empty()) overrideFails(o, path, "a key is dotted names, like planner.teb.invisible_human.weight");
    parts.push_back(part);
    part.clear();
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    overrideFails(o, path, "the value '" + o.value + "' is not valid YAML: " + sim::yamlProblem(e));
  }
  YAML::Node node = root;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = node[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      next = YAML::Node(YAML::NodeType::Map);
      node[parts[i]] = next;
    } else if (!next.IsMap()) {
      overrideFails(o, path, "'" + parts[i] + "' is not a mapping in the scenario, so it has no keys to set");
    }
    node.reset(next);
  }
  node[parts.back()] = value;
}

bool overrideCovers(const Override& o, const std::string& key) {
  return key == o.key || key.rfind(o.key + ".", 0) == 0 || key.rfind(o.key + "[", 0) == 0 ||
         o.key.rfind(key + ".", 0) == 0;
}

}  // namespace

Scenario loadScenario(const std::string& path) { return parseScenario(loadRoot(path), path); }

Scenario loadScenario(const std::string& path, const std::vector<Override>& overrides) {
  YAML::Node root = loadRoot(path);
  if (!root.IsMap()) return parseScenario(root, path);
  for (const auto& o : overrides) applyOverride(root, o, path);
  try {
    return parseScenario(root, path);
  } catch (const sim::InputError& e) {
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
      if (overrideCovers(*it, e.key())) overrideFails(*it, path, e.rule());
    }
    throw;
  }
}

StaticMap buildStaticMap(const Scenario& scenario) {
  StaticMap map;
  map.wall_polygons = sim::wallPolygons(scenario.map.walls);
  if (!scenario.map.file.empty()) {
    map.map_file_grid = sim::loadRosMap(scenario.map.file);
    map.grid = map.map_file_grid;
    sim::rasterizeWalls(map.wall_polygons, map.grid);
  } else {
    try {
      map.grid = sim::gridForWalls(map.wall_polygons, scenario.map.resolution, scenario.map.margin);
    } catch (const sim::InputError& e) {
      // The only rule gridForWalls has: too many cells for the resolution.
      throw sim::InputError(scenario.path, scenario.lines.map_resolution, "map." + e.key(), e.rule());
    }
  }
  return map;
}

namespace {

void checkDisc(const Scenario& scenario, const sim::DistanceField& field, const sim::Vec2& centre,
               double radius, int line, const std::string& key, const std::string& what) {
  const sim::OccupancyGrid& grid = field.grid();
  if (!grid.contains(centre)) {
    throw sim::InputError(scenario.path, line, key, what + " lies outside the map");
  }
  const double clearance = field.clearance(centre);
  if (clearance < radius) {
    throw sim::InputError(scenario.path, line, key,
                          what + " is inside a wall or closer to one than its radius (clearance " +
                              std::to_string(clearance) + " m < radius " + std::to_string(radius) + " m)");
  }
}

// Two bodies that start overlapping would be pushed apart by the physics at
// the first step, or never (a crowd at one point).
void checkApart(const Scenario& scenario, const sim::Vec2& a, double radius_a, const sim::Vec2& b,
                double radius_b, int line, const std::string& key, const std::string& what) {
  const double gap = (a - b).norm() - radius_a - radius_b;
  if (gap < 0.0) {
    throw sim::InputError(scenario.path, line, key,
                          what + " (centres " + sim::numberText((a - b).norm()) + " m apart, radii " +
                              sim::numberText(radius_a) + " m and " + sim::numberText(radius_b) + " m)");
  }
}

void checkStartsApart(const Scenario& scenario) {
  const RobotSpec& robot = scenario.robot;
  for (size_t i = 0; i < scenario.humans.size(); ++i) {
    const agents::HumanConfig& human = scenario.humans[i];
    const std::string key = "humans[" + std::to_string(i) + "]." + (human.track.empty() ? "start" : "track");
    const int line = scenario.lines.human_start[i];
    checkApart(scenario, human.start, human.radius, robot.start.position(), robot.radius, line, key,
               "human '" + human.name + "' starts overlapping the robot");
    for (size_t j = 0; j < i; ++j) {
      const agents::HumanConfig& other = scenario.humans[j];
      checkApart(scenario, human.start, human.radius, other.start, other.radius, line, key,
                 "human '" + human.name + "' starts overlapping human '" + other.name + "'");
    }
  }
}

}  // namespace

void validatePlacement(const Scenario& scenario, const sim::DistanceField& field) {
  const RobotSpec& robot = scenario.robot;
  checkDisc(scenario, field, robot.start.position(), robot.radius, scenario.lines.robot_start,
            "robot.start", "the robot's start");
  checkDisc(scenario, field, robot.goal.position(), robot.radius, scenario.lines.robot_goal,
            "robot.goal", "the robot's goal");
  for (size_t i = 0; i < scenario.humans.size(); ++i) {
    const agents::HumanConfig& human = scenario.humans[i];
    const std::string key = "humans[" + std::to_string(i) + "]";
    const std::string who = "human '" + human.name + "'";
    if (human.track.empty()) {
      checkDisc(scenario, field, human.start, human.radius, scenario.lines.human_start[i], key + ".start",
                who + "'s start");
    } else {
      // The body is made there; rows near a wall are warnings (scenario_warnings.cpp).
      checkDisc(scenario, field, human.start, human.radius, scenario.lines.human_start[i], key + ".track",
                who + "'s start on its track (" + human.track.file + " at time_offset " +
                    sim::numberText(human.track.time_offset) + " s)");
    }
    for (size_t k = 0; k < human.route.size(); ++k) {
      checkDisc(scenario, field, human.route[k].position, human.radius, scenario.lines.human_route[i][k],
                key + ".route[" + std::to_string(k) + "]", who + "'s waypoint " + std::to_string(k));
    }
  }
  checkStartsApart(scenario);
}

}  // namespace lookout::scenarios
