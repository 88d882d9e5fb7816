#include "lookout/apps/sweep_command.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "lookout/apps/stop_signals.hpp"
#include "lookout/apps/sweep_progress.hpp"
#include "lookout/experiments/run_results.hpp"
#include "lookout/experiments/sweep_outputs.hpp"
#include "lookout/experiments/sweep_runner.hpp"
#include "lookout/experiments/sweep_spec.hpp"
#include "lookout/planner/profiles.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::apps {

namespace {

struct SweepArgs {
  std::vector<std::string> scenarios;
  std::string spec_file;
  std::string planners;
  std::string seeds;
  std::vector<std::string> grid;
  bool canonical = false;
  int jobs = 0;
  std::string shard;
  std::string out;
  bool run_plots = false;
  bool videos = false;
  bool no_plots = false;
  bool quiet = false;
};

struct MergeArgs {
  std::vector<std::string> dirs;
  std::string out;
  bool no_plots = false;
  bool quiet = false;
};

experiments::SweepSpec specOf(const SweepArgs& args) {
  experiments::SweepSpec spec;
  if (!args.spec_file.empty()) {
    if (!args.scenarios.empty() || !args.planners.empty() || !args.seeds.empty() || !args.grid.empty()) {
      throw sim::InputError("--spec", 0, args.spec_file,
                            "give the scenarios, planners, seeds and grid in the sweep file or on the command "
                            "line, not both");
    }
    spec = experiments::readSweepFile(args.spec_file);
    spec.canonical = spec.canonical || args.canonical;
    return spec;
  }
  if (args.scenarios.empty()) {
    throw sim::InputError("lookout sweep", 0, "", "give one or more scenario files, or --spec SWEEP.yaml");
  }
  spec.scenarios = args.scenarios;
  if (!args.planners.empty()) spec.profiles = experiments::parseList(args.planners, "--planner");
  spec.seeds = experiments::parseSeeds(args.seeds.empty() ? "1-10" : args.seeds, "--seeds");
  for (const auto& text : args.grid) spec.grid.push_back(experiments::parseGridAxis(text));
  spec.canonical = args.canonical;
  return spec;
}

int runSweepCommand(const SweepArgs& args) {
  if (args.out.empty()) throw sim::InputError("lookout sweep", 0, "--out", "give the output folder, --out DIR");
  const experiments::SweepSpec spec = specOf(args);
  experiments::SweepOptions options;
  options.jobs = args.jobs > 0 ? args.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (!args.shard.empty()) options.shard = experiments::parseShard(args.shard);
  options.run_plots = args.run_plots;
  options.videos = args.videos;
  const experiments::LoadedSweep sweep = experiments::loadSweep(spec);

  options.cancel = StopSignals::flag();
  SweepProgressLine line(!args.quiet);
  options.progress = [&line](const experiments::SweepProgress& p) { line.update(p); };
  experiments::SweepOutcome outcome;
  int stop_code = 0;
  {
    StopSignals signals;
    outcome = experiments::runSweep(sweep, args.out, options);
    stop_code = StopSignals::exitCode();
  }
  line.finish();
  if (outcome.cancelled) {
    const int done = outcome.progress.skipped + outcome.progress.done;
    std::fprintf(stderr, "interrupted: %d of %d runs are complete in %s; run the same command again to go on\n", done,
                 outcome.progress.total, args.out.c_str());
    return stop_code;
  }
  const auto results = experiments::readResults(sweep.plan, args.out);
  std::vector<experiments::RunResult> mine;
  for (const auto& r : results) {
    if (options.shard.contains(r.key.index)) mine.push_back(r);
  }
  const experiments::OutputFiles files = experiments::writeSweepOutputs(sweep.plan, mine, args.out, !args.no_plots);
  if (!args.quiet) {
    std::printf("%d runs (%d run now, %d done before, %d failed); wrote", outcome.progress.total,
                outcome.progress.done, outcome.progress.skipped, outcome.progress.failed);
    for (const auto& f : files.written) std::printf(" %s", f.c_str());
    std::printf("\n");
  }
  for (const auto& failure : outcome.failures) std::fprintf(stderr, "failed: %s\n", failure.c_str());
  return outcome.failures.empty() ? 0 : 1;
}

int runMergeCommand(const MergeArgs& args) {
  if (args.out.empty()) throw sim::InputError("lookout sweep merge", 0, "--out", "give the output folder, --out DIR");
  const experiments::OutputFiles files = experiments::mergeSweeps(args.dirs, args.out, !args.no_plots);
  if (!args.quiet) {
    std::printf("merged %zu folders; wrote", args.dirs.size());
    for (const auto& f : files.written) std::printf(" %s", f.c_str());
    std::printf("\n");
  }
  return 0;
}

}  // namespace

void addSweepCommand(CLI::App& app, CommandAction& action) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "Run scenarios x planner profiles x seeds (x a parameter grid) in one process, and tabulate the results");
  sweep->footer(
      "Writes into --out: sweep.json, runs/SCENARIO/PROFILE/[POINT/]seed-N/{summary.json,log.csv}, runs.csv, "
      "table.md, table.csv, table.json, min_human_distance_m.png, time_to_goal_s.png.\n"
      "Run again with the same arguments to resume an interrupted sweep: complete runs are skipped.\n"
      "Exit codes: 0 done, 1 some runs failed (see runs.csv), 2 bad input, 130/143 interrupted.");
  std::string profiles;
  for (const auto& name : planner::plannerProfileNames()) profiles += (profiles.empty() ? "" : ", ") + name;
  sweep->add_option("scenarios", args->scenarios, "Scenario files (YAML)");
  sweep->add_option("--spec", args->spec_file, "A sweep file (scenarios, planners, seeds, grid) instead of the flags");
  sweep->add_option("--planner", args->planners,
                    "Profiles, comma-separated (default: each scenario's own). Known: " + profiles);
  sweep->add_option("--seeds", args->seeds, "Seeds: 1-20, 1,2,5 or 1-5,9 (default 1-10)");
  sweep->add_option("--grid", args->grid,
                    "A swept scenario key, KEY=V1,V2,... (planner.teb.invisible_human.weight=0,2,10); repeatable, "
                    "every combination is run");
  sweep->add_flag("--canonical", args->canonical, "Run the scenarios as written: no variation drawn from the seeds");
  sweep->add_option("--jobs,-j", args->jobs, "Episodes run at once (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  sweep->add_option("--shard", args->shard, "Run only the K-th of N slices of the runs, K/N");
  sweep->add_option("--out", args->out, "Output folder (required)");
  sweep->add_flag("--run-plots", args->run_plots, "Write path.png, distance.png and speed.png in each run's folder");
  sweep->add_flag("--videos", args->videos, "Write video.mp4 in each run's folder");
  sweep->add_flag("--no-plots", args->no_plots, "Do not draw the distribution figures");
  sweep->add_flag("--quiet", args->quiet, "Print nothing but errors");

  auto merge_args = std::make_shared<MergeArgs>();
  CLI::App* merge = sweep->add_subcommand("merge", "Merge the output folders of a sweep's shards into its tables");
  merge->add_option("dirs", merge_args->dirs, "The shards' output folders")->required();
  merge->add_option("--out", merge_args->out, "Output folder")->required();
  merge->add_flag("--no-plots", merge_args->no_plots, "Do not draw the distribution figures");
  merge->add_flag("--quiet", merge_args->quiet, "Print nothing but errors");
  merge->callback([merge_args, &action] { action = [merge_args] { return runMergeCommand(*merge_args); }; });
  // The sweep's own action is set only when merge was not chosen (CLI11 runs
  // the parent's callback after the subcommand's).
  sweep->callback([args, merge, &action] {
    if (merge->parsed()) return;
    action = [args] { return runSweepCommand(*args); };
  });
}

}  // namespace lookout::apps
