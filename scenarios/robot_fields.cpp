// The `robot:` block: start, goal, footprint and the base's limits. The
// sensors' blocks are read by the perception fields.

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
  if (f.has("limits")) {
    FieldReader l(f.node("limits"), file, "robot.limits");
    sim::DiffDriveLimits& limits = robot.limits;
    l.positive("max_forward", limits.max_forward);
    l.nonNegative("max_backward", limits.max_backward);
    l.positive("max_turn", limits.max_turn);
    l.positive("max_linear_accel", limits.max_linear_accel);
    l.positive("max_angular_accel", limits.max_angular_accel);
    l.finish();
  }
  if (f.has("sensors")) readSensors(f.node("sensors"), file, scenario);
  f.finish();
}

}  // namespace lookout::scenarios
