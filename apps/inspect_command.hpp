#pragma once
// `lookout inspect SCENARIO [--planner NAME] [--seed N] [--set K=V]...
//  [--from T] [--to T] [--band] [--csv]` runs the scenario as `lookout run`
// would (the same options give the same run, bit for bit) and prints its
// control steps from T to T: the robot and its command, the planner's mode,
// its local plan and the plan's cost per term, the people as tracked and as
// they were, the invisible humans and the passage. To see why a planner did
// what it did at a moment of a run. --csv prints one row per step instead.
// Nothing is written to disk.

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addInspectCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
