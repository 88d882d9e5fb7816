// A host program: registers its own planner as the profile "carrot", runs
// Lookout's built-in door scenario (or the scenario given) with it, and
// prints the summary as summary.json has it. Exit 0 at the goal without a
// collision, 1 otherwise, 2 for bad input (as `lookout run`).
//   carrot_door [SCENARIO.yaml] [SEED]

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "carrot_planner.hpp"
#include "lookout/planner/profiles.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/metrics.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/input_error.hpp"

int main(int argc, char** argv) {
  lookout::planner::registerPlannerProfile(
      "carrot", "a host's planner: a carrot on the global path, slowing for people ahead",
      [](const lookout::planner::PlannerParams&, const lookout::sim::RobotDescription& robot) {
        return std::make_unique<example::CarrotPlanner>(example::CarrotConfig{}, robot);
      });
  const std::string path = argc > 1 ? argv[1] : std::string(LOOKOUT_SCENARIO_DIR) + "/library/door.yaml";
  try {
    const lookout::scenarios::Scenario scenario = lookout::scenarios::loadScenario(path);
    lookout::scenarios::EpisodeOptions options;
    options.planner = "carrot";
    if (argc > 2) options.seed = std::strtoull(argv[2], nullptr, 10);
    lookout::scenarios::Episode episode(scenario, options);
    const lookout::scenarios::Summary summary = episode.run();
    std::cout << lookout::scenarios::summaryJson(summary) << "\n";
    const bool clean = summary.contacts.robot_human == 0 && summary.contacts.robot_wall == 0;
    return summary.reached_goal && clean ? 0 : 1;
  } catch (const lookout::sim::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
