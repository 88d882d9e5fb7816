#pragma once
// The planner's modes (paper section III-B), with the one table of their
// names: what log.csv, the frames and the plots show.

namespace lookout::planner {

enum class PlannerMode { Normal, PassThrough, ApproachingGoal };

// "normal", "pass_through", "approaching_goal".
const char* plannerModeName(PlannerMode mode);

}  // namespace lookout::planner
