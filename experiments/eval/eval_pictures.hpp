#pragma once
// One picture per failed pose (Table I: a false detection or a missed
// emergence point; Table II: the wrong passage), so that a person can see why: the scene as
// `lookout run` draws it (map, robot, map scan, the detector's invisible
// humans and passage) with the referee on top: each emergence point as a
// ring (green: found, magenta: missed), each false detection marked with a
// yellow disc (orange: overlap), and the referee's passage as a cyan line.
// Named failures/ROW_SET_truth-KIND_seen-KIND.png, ROW the pose's line in
// poses.csv (1 = the first pose).

#include <string>
#include <vector>

#include "lookout/experiments/eval/eval_run.hpp"

namespace lookout::experiments {

// At most `limit` pictures (limit < 0: all), in pose order; returns how
// many were drawn. One GL context at a time, on the calling thread.
enum class FailureKind { Detection, Passage };

int drawFailures(const EvalPlan& plan, const std::vector<PoseVerdict>& verdicts, const std::string& out_dir,
                 int limit, FailureKind kind);

}  // namespace lookout::experiments
