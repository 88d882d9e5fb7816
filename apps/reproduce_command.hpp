#pragma once
// `lookout reproduce [--budget small|full] [--repo DIR] [--seed S] [--jobs J]
// --out DIR`: the paper's Tables I, II and III in one run, with each figure
// beside the paper's, in DIR/REPORT.md (experiments/reproduce.hpp).

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addReproduceCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
