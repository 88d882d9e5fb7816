// What a sweep adds to each episode, on one core (pin with taskset), CPU
// time of this thread:
//   Episode/<scenario>: the canonical episode alone, built and run (the map,
//     distance field, world, planner; no files).
//   SweepRun/<scenario>: the same episode as the one run of a sweep (already
//     loaded and checked): its folder, log.csv, summary.json and sweep.json.
// SweepRun minus Episode is the fixed cost of an episode inside a sweep,
// against the 300-500 ms a process per episode pays (loading the GL stack,
// drawing two plots).

#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "lookout/experiments/sweep_runner.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"

#include "thread_time.hpp"

namespace {

using namespace lookout;

using bench::threadSeconds;

std::string library(const std::string& name) {
  return std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/" + name + ".yaml";
}

void Episode(benchmark::State& state, const std::string& name) {
  const scenarios::Scenario scenario = scenarios::loadScenario(library(name));
  scenarios::EpisodeOptions options;
  options.canonical = true;
  double cpu = 0.0;
  for (auto _ : state) {
    const double start = threadSeconds();
    scenarios::Episode episode(scenario, options);
    benchmark::DoNotOptimize(episode.run());
    cpu += threadSeconds() - start;
  }
  state.counters["cpu_ms"] = 1e3 * cpu / state.iterations();
}
BENCHMARK_CAPTURE(Episode, door, std::string("door"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Episode, corridor, std::string("corridor"))->Unit(benchmark::kMillisecond);

void SweepRun(benchmark::State& state, const std::string& name) {
  experiments::SweepSpec spec;
  spec.scenarios = {library(name)};
  spec.seeds = {1};
  spec.canonical = true;
  const experiments::LoadedSweep sweep = experiments::loadSweep(spec);
  const std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("lookout_sweep_bench_" + std::to_string(getpid()));
  experiments::SweepOptions options;
  options.jobs = 1;  // on this thread
  double cpu = 0.0;
  int i = 0;
  for (auto _ : state) {
    const std::string dir = (root / std::to_string(i++)).string();
    const double start = threadSeconds();
    const experiments::SweepOutcome outcome = experiments::runSweep(sweep, dir, options);
    cpu += threadSeconds() - start;
    if (outcome.progress.done != 1) state.SkipWithError("the run did not run");
  }
  std::filesystem::remove_all(root);
  state.counters["cpu_ms"] = 1e3 * cpu / state.iterations();
}
BENCHMARK_CAPTURE(SweepRun, door, std::string("door"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(SweepRun, corridor, std::string("corridor"))->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
