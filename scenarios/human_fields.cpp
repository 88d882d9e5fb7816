// The `humans:` list: each human's body, route, start trigger and reaction.
// The body and the reaction are read from agents::humanFields(), the trigger
// by readTrigger (trigger_fields.cpp); the route by hand.

#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

namespace {

// A building's crowd: the band planner is measured with 20 people in view
// (bench/), and every person is a body stepped at each physics step.
constexpr size_t kMaxHumans = 200;

void readRoute(const YAML::Node& node, const std::string& file, const std::string& key,
               agents::HumanConfig& human, std::vector<int>& lines) {
  if (!node.IsSequence()) throw sim::InputError(file, lineOf(node), key, "expected a list of waypoints");
  for (size_t k = 0; k < node.size(); ++k) {
    const YAML::Node item = node[k];
    const std::string item_key = key + "[" + std::to_string(k) + "]";
    agents::Waypoint waypoint;
    if (item.IsSequence()) {
      waypoint.position = readPoint(item, file, item_key);
    } else {
      FieldReader w(item, file, item_key);
      w.require("at");
      w.point("at", waypoint.position);
      w.nonNegative("wait", waypoint.wait_s);
      w.finish();
    }
    human.route.push_back(waypoint);
    lines.push_back(lineOf(item));
  }
}

}  // namespace

void readHumans(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  if (!node.IsDefined() || node.IsNull()) return;
  if (!node.IsSequence()) throw sim::InputError(file, lineOf(node), "humans", "expected a list of humans");
  if (node.size() > kMaxHumans) {
    throw sim::InputError(file, lineOf(node[kMaxHumans]), "humans[" + std::to_string(kMaxHumans) + "]",
                          "at most " + std::to_string(kMaxHumans) + " humans in one scenario");
  }
  for (size_t i = 0; i < node.size(); ++i) {
    const std::string key = "humans[" + std::to_string(i) + "]";
    FieldReader f(node[i], file, key);
    agents::HumanConfig human;
    human.name = "h" + std::to_string(i);
    f.require("start");
    // name, start, radius, speed, loop and the reaction block.
    readFields(f, agents::humanFields(), human);
    std::vector<int> route_lines;
    if (f.has("route")) readRoute(f.node("route"), file, key + ".route", human, route_lines);
    if (f.has("trigger")) readTrigger(f.node("trigger"), file, key + ".trigger", human.trigger);
    f.finish();
    checkRelations(f, agents::humanFields(), human);
    if (human.loop && human.route.size() < 2) f.fail("loop", "a looping route needs at least 2 waypoints");
    for (const auto& other : scenario.humans) {
      if (other.name == human.name) f.fail("name", "two humans are named '" + human.name + "'");
    }
    scenario.humans.push_back(human);
    scenario.lines.human_start.push_back(lineOf(f.node("start")));
    scenario.lines.human_route.push_back(route_lines);
  }
}

}  // namespace lookout::scenarios
