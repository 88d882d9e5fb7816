#pragma once
// Each subcommand of `lookout` lives in its own file and registers itself on
// the CLI11 app: addXCommand(app, action) adds the subcommand, and when it is
// chosen sets `action` to the function that runs it. main() runs the action
// and turns sim::InputError into exit code 2, anything else into 1.

#include <functional>

#include <CLI/CLI.hpp>

namespace lookout::apps {

using CommandAction = std::function<int()>;  // returns the exit code

}  // namespace lookout::apps
