#pragma once
// `lookout sweep` and `lookout sweep merge`: many episodes in one process
// (experiments/), with a progress line, Ctrl-C that stops cleanly (the runs
// done are kept; the same command resumes), and the tables at the end.

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addSweepCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
