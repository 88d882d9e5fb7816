#pragma once
// The sweep's tables: per scenario x grid point x profile, the number of
// runs, the success, collision and time-limit rates, and for every metric
// (wall-clock ones aside) n, mean, standard deviation, 95 % confidence
// interval of the mean, min and max. Computed from the runs in run order,
// so that the same runs give the same bytes, whoever ran them.
//
//   table.md    a section per scenario, the headline metrics as mean +- sd
//   table.csv   one row per group, every metric's statistics in columns
//   table.json  the same, nested

#include <string>
#include <vector>

#include "lookout/experiments/run_results.hpp"
#include "lookout/experiments/stats.hpp"
#include "lookout/experiments/sweep_plan.hpp"

namespace lookout::experiments {

struct MetricStats {
  std::string metric;
  SampleStats stats;  // over the complete runs where the metric is a number
};

struct GroupStats {
  int scenario = 0;
  int point = 0;
  std::string profile;
  int runs = 0;      // complete runs
  int failed = 0;    // runs that ended in an error
  int missing = 0;   // runs not (yet) run
  double success_rate = 0.0;     // reached the goal
  double collision_rate = 0.0;   // touched a person or a wall at least once
  double time_limit_rate = 0.0;  // ended at the time limit
  std::vector<MetricStats> metrics;

  const SampleStats* find(const std::string& metric) const;
};

// The groups in run order (scenario, point, profile).
std::vector<GroupStats> groupStats(const std::vector<RunResult>& results);

std::string tableMarkdown(const SweepPlan& plan, const std::vector<GroupStats>& groups);
std::string tableCsv(const SweepPlan& plan, const std::vector<GroupStats>& groups);
std::string tableJson(const SweepPlan& plan, const std::vector<GroupStats>& groups);

}  // namespace lookout::experiments
