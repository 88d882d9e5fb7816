#pragma once
// The sweep's figures: for the minimum human distance and the time to goal,
// one figure each, a group per scenario and a box per profile (and grid
// point), every run drawn as a dot over its box.

#include <string>
#include <vector>

#include "lookout/experiments/run_results.hpp"
#include "lookout/experiments/sweep_plan.hpp"

namespace lookout::experiments {

// Writes DIR/min_human_distance_m.png and DIR/time_to_goal_s.png; returns their paths.
std::vector<std::string> writeSweepPlots(const SweepPlan& plan, const std::vector<RunResult>& results,
                                         const std::string& dir);

}  // namespace lookout::experiments
