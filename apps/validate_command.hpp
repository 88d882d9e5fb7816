#pragma once
// `lookout validate SCENARIO`: loads and checks a scenario file without
// running it (schema, map files, placements, planner profile).

#include "lookout/apps/command.hpp"

namespace lookout::apps {

void addValidateCommand(CLI::App& app, CommandAction& action);

}  // namespace lookout::apps
