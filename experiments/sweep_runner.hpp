#pragma once
// Runs a sweep's episodes in parallel inside one process and writes each
// run's folder (see sweep_plan.hpp for the names):
//
//   DIR/sweep.json                       the plan and the shard
//   DIR/runs/.../seed-N/summary.json     the run's metrics
//   DIR/runs/.../seed-N/log.csv          its steps
//   DIR/runs/.../seed-N/error.txt        instead, when the run failed
//
// Each run is independent of every other (its own world, planner and seeded
// generator), so the results do not depend on --jobs or on what else runs.
// A run's files are written whole or not at all; a folder that holds a
// summary.json is complete and is skipped when the sweep is run again, so an
// interrupted sweep resumes where it stopped.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "lookout/experiments/sweep_plan.hpp"
#include "lookout/experiments/sweep_spec.hpp"
#include "lookout/scenarios/scenario.hpp"

namespace lookout::experiments {

// The plan with every scenario loaded at every grid point, checked before
// anything runs: a bad scenario, grid value or profile is an InputError
// before the first episode.
struct LoadedSweep {
  SweepPlan plan;
  std::vector<std::vector<scenarios::Scenario>> scenarios;  // [scenario][point]
};

LoadedSweep loadSweep(const SweepSpec& spec);

struct SweepProgress {
  int total = 0;    // runs in this shard
  int skipped = 0;  // complete before this sweep started
  int done = 0;     // finished by this sweep (failures included)
  int failed = 0;
};

struct SweepOptions {
  int jobs = 1;
  Shard shard;
  bool run_plots = false;  // path.png, distance.png and speed.png in each run's folder
  bool videos = false;     // video.mp4 in each run's folder
  const std::atomic<bool>* cancel = nullptr;
  // Called after each run (from the thread that ran it, one call at a time).
  std::function<void(const SweepProgress&)> progress;
};

struct SweepOutcome {
  SweepProgress progress;
  bool cancelled = false;
  std::vector<std::string> failures;  // "FOLDER: message", in run order
};

// Runs the shard's runs not yet complete in `dir`. Throws sim::InputError
// when `dir` holds another sweep (its sweep.json differs).
SweepOutcome runSweep(const LoadedSweep& sweep, const std::string& dir, const SweepOptions& options);

}  // namespace lookout::experiments
