// lookout: the command line. Each subcommand registers itself from its own
// file; main() runs the chosen one and maps errors to exit codes
// (0 done, 2 bad input, 1 internal failure).

#include <cstdio>
#include <exception>
#include <string>

#include "lookout/apps/command.hpp"
#include "lookout/apps/config_command.hpp"
#include "lookout/apps/detect_command.hpp"
#include "lookout/apps/eval_command.hpp"
#include "lookout/apps/inspect_command.hpp"
#include "lookout/apps/maze_command.hpp"
#include "lookout/apps/plot_command.hpp"
#include "lookout/apps/reproduce_command.hpp"
#include "lookout/apps/run_command.hpp"
#include "lookout/apps/sweep_command.hpp"
#include "lookout/apps/validate_command.hpp"
#include "lookout/scenarios/version.hpp"
#include "lookout/sim/input_error.hpp"

namespace {

// CLI11 says only "A subcommand is required" for `lookout foo`: name it.
bool unknownCommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  std::string known;
  for (const CLI::App* command : app.get_subcommands({})) {
    if (command->check_name(argv[1])) return false;
    known += (known.empty() ? "" : ", ") + command->get_name();
  }
  std::fprintf(stderr, "error: unknown command '%s' (known: %s)\nRun `lookout --help` for more information.\n",
               argv[1], known.c_str());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Lookout: a headless 2D social-navigation simulator with invisible-human anticipation."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("lookout ") + lookout::scenarios::lookoutVersion() + " (commit " +
                                        lookout::scenarios::lookoutGitCommit() + ")");
  app.footer(
      "Exit codes: 0 done (a run that missed its goal is still done), 2 bad input (the message names "
      "the file, the line and the key), 1 internal failure.\nRun `lookout COMMAND --help` for a command's options.");
  lookout::apps::CommandAction action;
  lookout::apps::addRunCommand(app, action);
  lookout::apps::addValidateCommand(app, action);
  lookout::apps::addDetectCommand(app, action);
  lookout::apps::addMazeCommand(app, action);
  lookout::apps::addEvalCommand(app, action);
  lookout::apps::addSweepCommand(app, action);
  lookout::apps::addReproduceCommand(app, action);
  lookout::apps::addConfigCommand(app, action);
  lookout::apps::addPlotCommand(app, action);
  lookout::apps::addInspectCommand(app, action);

  if (unknownCommand(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return action ? action() : 2;
  } catch (const lookout::sim::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 1;
  }
}
