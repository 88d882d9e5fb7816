#pragma once
// What `lookout validate` reports beside the errors: a scenario that loads
// and runs, but most likely not as its author meant. Warnings, not errors,
// since each can be meant (a no-path run tests the no-path ending); the run
// accepts them, and `validate --strict` turns them into exit code 2.
//   - the goal cannot be reached: no collision-free path for the robot's
//     footprint from the start (the run would end at once, no_path);
//   - a human's route leg crosses a wall (the person would be held at it);
//   - the robot's start has no yaw ([x, y]: it starts facing +x).

#include <string>
#include <vector>

#include "lookout/scenarios/scenario.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/distance_field.hpp"

namespace lookout::scenarios {

struct ScenarioWarning {
  std::string file;
  int line = 0;
  std::string key;
  std::string text;

  // "FILE:LINE: KEY: TEXT", as an error reads.
  std::string message() const;
};

std::vector<ScenarioWarning> scenarioWarnings(const Scenario& scenario, const sim::DistanceField& field);

}  // namespace lookout::scenarios
