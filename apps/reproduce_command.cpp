#include "lookout/apps/reproduce_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "lookout/experiments/reproduce.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::apps {

namespace {

struct ReproduceArgs {
  std::string budget = "small";
  std::string repo = ".";
  std::uint64_t seed = 1;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string out;
};

int runReproduce(const ReproduceArgs& args) {
  const experiments::ReproduceBudget* budget = experiments::reproduceBudget(args.budget);
  if (!budget) {
    throw sim::InputError("lookout reproduce", 0, "--budget", "must be small or full, got '" + args.budget + "'");
  }
  if (args.jobs < 1) throw sim::InputError("lookout reproduce", 0, "--jobs", "must be at least 1");
  experiments::ReproduceOptions options;
  options.repo = args.repo;
  options.out = args.out;
  options.budget = *budget;
  options.seed = args.seed;
  options.jobs = args.jobs;
  const auto start = std::chrono::steady_clock::now();
  const auto figures = experiments::reproduce(options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("| table | figure | paper | Lookout |\n| --- | --- | ---: | ---: |\n");
  for (const auto& f : figures) {
    std::printf("| %s | %s | %.4g | %.4g |\n", f.table.c_str(), f.what.c_str(), f.paper, f.lookout);
  }
  std::printf("budget %s in %.1f s with %d jobs; report in %s/REPORT.md\n", budget->name.c_str(), seconds, args.jobs,
              args.out.c_str());
  return 0;
}

}  // namespace

void addReproduceCommand(CLI::App& app, CommandAction& action) {
  auto args = std::make_shared<ReproduceArgs>();
  CLI::App* command = app.add_subcommand(
      "reproduce",
      "The paper's Tables I, II and III (eval detection, eval passages, the corridor sweep) into OUT/REPORT.md");
  command->add_option("--budget", args->budget, "small (CI: a few poses and seeds) or full (the paper's scale)")
      ->capture_default_str();
  command->add_option("--repo", args->repo, "Lookout's checkout (holds scenarios/maps and scenarios/library)")
      ->capture_default_str();
  command->add_option("--seed", args->seed, "Seed of the poses and the mazes")->capture_default_str();
  command->add_option("--jobs", args->jobs, "Threads")->capture_default_str();
  command->add_option("--out", args->out, "Output folder")->required();
  command->callback([args, &action] { action = [args] { return runReproduce(*args); }; });
}

}  // namespace lookout::apps
