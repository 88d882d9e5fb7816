#pragma once
// The results of a sweep's runs, read back from their folders: the metrics
// of each summary.json, or the failure of error.txt. Reading them from disk,
// whether the runs ran just now, in an earlier interrupted sweep or in
// another shard, is what makes a merge equal to one sweep.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lookout/experiments/sweep_plan.hpp"

namespace lookout::experiments {

struct RunResult {
  RunKey key;
  bool complete = false;  // a summary.json was found
  bool failed = false;    // an error.txt was found instead
  std::string error;
  std::string end_reason;
  // Every number of summary.json (booleans as 0 and 1; null as none), in
  // metricOrder()'s order; per-human entries are left to the run's folder.
  std::vector<std::pair<std::string, std::optional<double>>> metrics;

  std::optional<double> metric(const std::string& name) const;
};

// Reads the runs of `plan` that `dir` holds (complete or failed); the others
// come back with complete and failed both false.
std::vector<RunResult> readResults(const SweepPlan& plan, const std::string& dir);

// Wall-clock measurements (names ending in _ms or _wall_s, and wall_time_s):
// in runs.csv, never in the tables, since they differ from one run of the
// same episode to the next.
bool isWallClock(const std::string& metric);

// The metric names of the results in a fixed order: the ones Lookout writes
// today in the order of summary.json's reference, then any others by name.
std::vector<std::string> metricOrder(const std::vector<RunResult>& results);

// runs.csv: one row per run of the plan, in run order.
std::string runsCsv(const SweepPlan& plan, const std::vector<RunResult>& results);

// A number as the tables and runs.csv print it: the shortest text that reads
// back to the same double.
std::string numberText(double value);

}  // namespace lookout::experiments
