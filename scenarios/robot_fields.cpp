// The `robot:` block: start, goal, footprint and the base's limits. The
// sensors' blocks are read by the perception fields.

#include "scenarios/field_yaml.hpp"
#include "scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

void readRobot(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "robot");
  RobotSpec& robot = scenario.robot;
  f.require("start");
  f.require("goal");
  f.pose("start", robot.start, true);
  f.pose("goal", robot.goal, true);
  scenario.lines.robot_start = lineOf(f.node("start"));
  scenario.lines.robot_goal = lineOf(f.node("goal"));
  f.positive("goal_tolerance", robot.goal_tolerance);
  f.number("radius", robot.radius, 0.05, 5.0);
  if (f.has("limits")) readBlock(f.node("limits"), file, "robot.limits", sim::diffDriveLimitsFields(), robot.limits);
  if (f.has("sensors")) readSensors(f.node("sensors"), file, scenario);
  f.finish();
}

}  // namespace lookout::scenarios
