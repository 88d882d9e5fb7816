#include "apps/validate_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "scenarios/episode.hpp"
#include "scenarios/scenario_loader.hpp"

namespace lookout::apps {

void addValidateCommand(CLI::App& app, CommandAction& action) {
  auto path = std::make_shared<std::string>();
  CLI::App* command = app.add_subcommand("validate", "Check a scenario file without running it");
  command->add_option("scenario", *path, "Scenario file (YAML)")->required();
  command->callback([path, &action] {
    action = [path] {
      const scenarios::Scenario scenario = scenarios::loadScenario(*path);
      // Building the episode loads the map, checks placements and the profile.
      const scenarios::Episode episode(scenario);
      std::printf("%s: ok (%zu humans, planner %s)\n", path->c_str(), scenario.humans.size(),
                  scenario.planner.params.profile.c_str());
      return 0;
    };
  });
}

}  // namespace lookout::apps
