#pragma once
// `lookout eval detection|passages [MAP.yaml...] [--mazes M] [--maze-size N]
// --poses N --seed S [--jobs J] --out DIR`: the detectors judged by the
// referee (groundtruth/) at N random poses per map; Table I (detection) or
// Table II (passages) as table1.md / .csv / .json or table2.*, and
// poses.csv, one line per pose.

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addEvalCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
