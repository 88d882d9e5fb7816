// The `simulation:` and `render:` blocks: the clock, the seed, when an
// episode ends, and how it is drawn (their lists: scenario_field_lists.cpp).

#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_field_lists.hpp"
#include "lookout/scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

void readSimulation(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  readBlock(node, file, "simulation", simulationFields(), scenario.simulation);
}

void readRender(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  readBlock(node, file, "render", renderFields(), scenario.render);
}

}  // namespace lookout::scenarios
