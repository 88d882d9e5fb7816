#include "lookout/apps/inspect_command.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "lookout/apps/run_command.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/scenarios/step_text.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::apps {

namespace {

struct InspectOptions {
  std::string scenario;
  std::string planner;
  std::uint64_t seed = 0;
  bool has_seed = false;
  bool canonical = false;
  std::vector<std::string> sets;
  double from = 0.0;
  double to = std::numeric_limits<double>::infinity();
  bool band = false;
  bool csv = false;
};

// The steps in [from, to], printed as they are recorded.
class StepPrinter : public scenarios::EpisodeObserver {
 public:
  explicit StepPrinter(const InspectOptions& options) : options_(options) {}

  void step(const scenarios::StepRecord& record) override {
    if (record.time < options_.from - 1e-9 || record.time > options_.to + 1e-9) return;
    if (!options_.csv) {
      std::fputs(scenarios::stepText(record, {options_.band}).c_str(), stdout);
      return;
    }
    if (!header_written_) {
      for (const planner::TermCost& c : record.plan_costs) terms_.push_back(c.name);
      std::fputs(scenarios::stepCsvHeader(terms_).c_str(), stdout);
      header_written_ = true;
    }
    std::fputs(scenarios::stepCsvRow(record, terms_).c_str(), stdout);
  }

 private:
  const InspectOptions& options_;
  bool header_written_ = false;
  std::vector<std::string> terms_;  // the cost columns, from the first step printed
};

int runInspect(const InspectOptions& options) {
  if (!std::isfinite(options.from) || options.from < 0.0) {
    throw sim::InputError("--from", 0, std::to_string(options.from), "must be a time >= 0 (s)");
  }
  if (!(options.to >= options.from)) {
    throw sim::InputError("--to", 0, std::to_string(options.to), "must not be before --from");
  }
  const scenarios::Scenario scenario = scenarios::loadScenario(options.scenario, parseSets(options.sets, "--set"));
  scenarios::Episode episode(
      scenario, episodeOptionsFrom(options.planner,
                                   options.has_seed ? std::optional<std::uint64_t>(options.seed) : std::nullopt,
                                   options.canonical));
  StepPrinter printer(options);
  episode.addObserver(&printer);
  // Up to the window's end only: the steps after it print nothing.
  episode.start();
  while (!episode.ended() && episode.sensedStep().time <= options.to + 1e-9) episode.step();
  std::fflush(stdout);
  return 0;
}

}  // namespace

void addInspectCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<InspectOptions>();
  CLI::App* command = app.add_subcommand(
      "inspect", "Run a scenario and print its control steps: command, mode, local plan, cost per term, people");
  command->add_option("scenario", options->scenario, "Scenario file (YAML)")->required();
  command->add_option("--planner", options->planner, "Planner profile, overriding the scenario's");
  CLI::Option* seed = command->add_option("--seed", options->seed, "Seed, overriding the scenario's");
  command->add_flag("--canonical", options->canonical, "Run the scenario as written, without its variation");
  command->add_option("--set", options->sets, "Set a scenario key, KEY=VALUE with a dotted key");
  command->add_option("--from", options->from, "First step to print, s of simulated time (default 0)");
  command->add_option("--to", options->to, "Last step to print, s (default the end); the run stops there");
  command->add_flag("--band", options->band, "Print every pose of each local plan");
  command->add_flag("--csv", options->csv, "One CSV row per step (a column per cost term) instead of text");
  command->callback([options, seed, &action] {
    options->has_seed = seed->count() > 0;
    action = [options] { return runInspect(*options); };
  });
}

}  // namespace lookout::apps
