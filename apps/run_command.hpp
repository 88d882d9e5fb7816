#pragma once
// `lookout run SCENARIO [--planner NAME] [--seed N] [--out DIR] [--video FILE]
// [--frames DIR] [--quiet]`: runs one episode, writes DIR/summary.json,
// DIR/log.csv and the plots, and prints a one-line summary.

#include "apps/command.hpp"

namespace lookout::apps {

void addRunCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
