#include "lookout/apps/config_command.hpp"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "lookout/apps/run_command.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/scenarios/scenario_writer.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::apps {

namespace {

struct ConfigOptions {
  std::string scenario;
  bool print = false;
  bool reference = false;
  std::string planner;
  std::uint64_t seed = 0;
  bool has_seed = false;
  std::vector<std::string> sets;
};

int runConfig(const ConfigOptions& options) {
  if (options.reference) {
    if (!options.scenario.empty()) {
      throw sim::InputError("--reference", 0, options.scenario, "takes no scenario (the reference is of every key)");
    }
    std::fputs(scenarios::writeScenarioReference().c_str(), stdout);
    return 0;
  }
  if (options.scenario.empty()) throw sim::InputError("config", 0, "SCENARIO", "needs a scenario file, or --reference");
  // --planner and --seed are overrides like any other, checked by the same rules.
  std::vector<scenarios::Override> overrides;
  if (!options.planner.empty()) overrides.push_back({"planner.profile", options.planner, "--planner", 0});
  if (options.has_seed) overrides.push_back({"simulation.seed", std::to_string(options.seed), "--seed", 0});
  for (const auto& o : parseSets(options.sets, "--set")) overrides.push_back(o);
  const scenarios::Scenario scenario = scenarios::loadScenario(options.scenario, overrides);
  std::fputs(scenarios::writeScenarioYaml(scenario).c_str(), stdout);
  return 0;
}

}  // namespace

void addConfigCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<ConfigOptions>();
  CLI::App* command = app.add_subcommand(
      "config", "Print a scenario as resolved (every key, defaults included), or the reference of every key");
  command->add_option("scenario", options->scenario, "Scenario file (YAML)");
  command->add_flag("--print", options->print, "Print the resolved scenario (the default with a scenario)");
  command->add_flag("--reference", options->reference, "Print the reference of every scenario key (Markdown)");
  command->add_option("--planner", options->planner, "Planner profile, overriding the scenario's");
  CLI::Option* seed = command->add_option("--seed", options->seed, "Seed, overriding the scenario's");
  command->add_option("--set", options->sets, "Set a scenario key, KEY=VALUE with a dotted key");
  command->callback([options, seed, &action] {
    options->has_seed = seed->count() > 0;
    action = [options] { return runConfig(*options); };
  });
}

}  // namespace lookout::apps
