// The robot's `sensors:` (lidar and map scan) and the top-level
// `perception:` block (tracker, invisible-human and passage detectors), both
// read from the perception layer's field lists.

#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

void readSensors(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  readBlock(node, file, "robot.sensors", perception::sensorFields(), scenario.robot.perception);
}

void readPerception(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  readBlock(node, file, "perception", perception::perceptionFields(), scenario.robot.perception);
}

}  // namespace lookout::scenarios
