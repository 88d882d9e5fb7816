#pragma once
// `lookout plot RUN_DIR... [--out FILE.png|.svg|.pdf] [--scenario FILE.yaml]`:
// several runs' robot paths overlaid on their map (experiments/run_overlay.hpp).

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addPlotCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
