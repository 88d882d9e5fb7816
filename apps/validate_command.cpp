#include "lookout/apps/validate_command.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/scenarios/scenario_warnings.hpp"
#include "lookout/sim/distance_field.hpp"

namespace lookout::apps {

namespace {

struct ValidateOptions {
  std::string path;
  bool strict = false;
};

int validate(const ValidateOptions& options) {
  const scenarios::Scenario scenario = scenarios::loadScenario(options.path);
  // Building the episode loads the map, checks placements and the profile.
  const scenarios::Episode episode(scenario);
  const sim::DistanceField field(scenarios::buildStaticMap(scenario).grid);
  const std::vector<scenarios::ScenarioWarning> warnings = scenarios::scenarioWarnings(scenario, field);
  for (const auto& w : warnings) std::fprintf(stderr, "warning: %s\n", w.message().c_str());
  const std::string count =
      warnings.empty() ? "" : ", " + std::to_string(warnings.size()) + (warnings.size() == 1 ? " warning" : " warnings");
  if (options.strict && !warnings.empty()) {
    std::fprintf(stderr, "error: %s: --strict: %zu warning%s\n", options.path.c_str(), warnings.size(),
                 warnings.size() == 1 ? "" : "s");
    return 2;
  }
  std::printf("%s: ok (%zu humans, planner %s%s)\n", options.path.c_str(), scenario.humans.size(),
              scenario.planner.params.profile.c_str(), count.c_str());
  return 0;
}

}  // namespace

void addValidateCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* command = app.add_subcommand(
      "validate", "Check a scenario file without running it; warns of an unreachable goal, a human route "
                  "through a wall and a start without a yaw");
  command->add_option("scenario", options->path, "Scenario file (YAML)")->required();
  command->add_flag("--strict", options->strict, "Treat warnings as errors (exit 2)");
  command->callback([options, &action] {
    action = [options] { return validate(*options); };
  });
}

}  // namespace lookout::apps
