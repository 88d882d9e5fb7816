#pragma once
// An evaluation: every map's poses judged (eval_pose.hpp), in parallel over
// poses. The verdicts come back in map order, then pose order, whatever the
// number of threads, so the tables are the same bytes for any --jobs.

#include <vector>

#include "lookout/experiments/eval/eval_maps.hpp"
#include "lookout/experiments/eval/eval_pose.hpp"

namespace lookout::experiments {

struct EvalPlan {
  std::vector<EvalMap> maps;
  int poses = 100;         // per map
  std::uint64_t seed = 1;  // map i's poses are drawn from seed + 7919 i
  int jobs = 1;
  perception::PerceptionConfig perception;  // the detectors as `lookout detect` runs them
  EvalRules rules;
};

std::vector<PoseVerdict> runEval(const EvalPlan& plan);

}  // namespace lookout::experiments
