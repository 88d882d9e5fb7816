#pragma once
// `lookout maze --style S [--width W --height H | --size N] [--cell M]
// [--wall M] [--resolution M] [--seed N] --out FILE.yaml`: a random maze as
// a ROS map (FILE.yaml and FILE.pgm beside it).

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addMazeCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
