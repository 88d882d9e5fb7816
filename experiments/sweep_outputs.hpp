#pragma once
// What a sweep (or a merge of its shards) writes at the top of its output
// folder, all from the runs' folders: runs.csv, table.md, table.csv,
// table.json, and the distribution plots min_human_distance_m.png and
// time_to_goal_s.png (a box and the runs of each profile, per scenario).
// Every file is written whole (temporary file, then rename).

#include <string>
#include <vector>

#include "lookout/experiments/run_results.hpp"
#include "lookout/experiments/sweep_plan.hpp"

namespace lookout::experiments {

struct OutputFiles {
  std::vector<std::string> written;  // paths, in the order written
};

// `plots`: draw the PNG figures (OSMesa); the tables do not need them.
OutputFiles writeSweepOutputs(const SweepPlan& plan, const std::vector<RunResult>& results, const std::string& dir,
                              bool plots);

// `lookout sweep merge DIR... --out OUT`: the shards' folders must hold the
// same plan; each run is taken from the folder whose shard owns it (or any
// folder that has it complete). Throws sim::InputError naming the first run
// that no folder has, or a folder of another sweep. Writes OUT/sweep.json
// (unsharded) and the outputs above.
OutputFiles mergeSweeps(const std::vector<std::string>& dirs, const std::string& out, bool plots);

}  // namespace lookout::experiments
