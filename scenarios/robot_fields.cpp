// The `robot:` block: start, goal, footprint and the base's limits. The
// sensors' blocks are read by the perception fields.

#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_field_lists.hpp"
#include "lookout/scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

void readRobot(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "robot");
  RobotSpec& robot = scenario.robot;
  f.require("start");
  f.require("goal");
  readFields(f, robotFields(), robot);
  scenario.lines.robot_start = lineOf(f.node("start"));
  scenario.lines.robot_start_has_yaw = f.node("start").IsSequence() && f.node("start").size() >= 3;
  scenario.lines.robot_goal = lineOf(f.node("goal"));
  if (f.has("sensors")) readSensors(f.node("sensors"), file, scenario);
  f.finish();
  checkRelations(f, robotFields(), robot);
}

}  // namespace lookout::scenarios
