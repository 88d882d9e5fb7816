#pragma once
// `lookout detect MAP.yaml --pose X,Y,YAW [--json] [--scan]` and
// `lookout detect MAP.yaml --poses FILE.csv [--json] [--scan]`: the map scan
// and both detectors (invisible humans, passages) at robot poses on a ROS
// map, as text or as one JSON object per line.

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addDetectCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
