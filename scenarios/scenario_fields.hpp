#pragma once
// The pieces of the scenario loader, one per block of the file. Internal to
// scenarios/.

#include <string>

#include "lookout/scenarios/scenario.hpp"
#include "lookout/scenarios/yaml_fields.hpp"

namespace lookout::scenarios {

void readMap(const YAML::Node& node, const std::string& file, Scenario& scenario);
void readRobot(const YAML::Node& node, const std::string& file, Scenario& scenario);
void readSensors(const YAML::Node& node, const std::string& file, Scenario& scenario);
void readPerception(const YAML::Node& node, const std::string& file, Scenario& scenario);
void readHumans(const YAML::Node& node, const std::string& file, Scenario& scenario);
// A trigger of any registered kind: its name alone when it takes no
// parameter (`immediately`), else a mapping of its name to its value
// (`{at_time: 2}`), the kind's field list's one field. `key` is the
// trigger's own ("humans[0].trigger").
void readTrigger(const YAML::Node& node, const std::string& file, const std::string& key,
                 agents::StartTrigger& trigger);
void readPlanner(const YAML::Node& node, const std::string& file, Scenario& scenario);
void readSimulation(const YAML::Node& node, const std::string& file, Scenario& scenario);
void readVariation(const YAML::Node& node, const std::string& file, Scenario& scenario);
void readRender(const YAML::Node& node, const std::string& file, Scenario& scenario);

}  // namespace lookout::scenarios
