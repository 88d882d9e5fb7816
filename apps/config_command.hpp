#pragma once
// `lookout config [--print] SCENARIO [--planner NAME] [--seed N] [--set K=V]...`
// prints the resolved scenario: every key with the value a run would use,
// as a scenario file that loads back to the same scenario.
// `lookout config --reference` prints the reference of every key
// (docs/scenario-reference.md), generated from the same field lists.

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addConfigCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
