#include "lookout/apps/plot_command.hpp"

#include <cstdio>
#include <memory>

#include "lookout/experiments/run_overlay.hpp"

namespace lookout::apps {

void addPlotCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<experiments::RunOverlayOptions>();
  CLI::App* command = app.add_subcommand("plot", "Overlay the robot paths of several runs on their map, with a legend");
  command->add_option("runs", options->run_dirs, "Run folders (each a `lookout run --out`)")->required();
  command->add_option("--out", options->out, "The figure: FILE.png, .svg or .pdf (default paths.png)");
  command->add_option("--scenario", options->scenario,
                      "Scenario whose map to use for run folders without scenario.resolved.yaml (older runs)");
  command->callback([options, &action] {
    action = [options] {
      const std::string written = experiments::writeRunOverlay(*options);
      std::printf("wrote %s (%zu runs)\n", written.c_str(), options->run_dirs.size());
      return 0;
    };
  });
}

}  // namespace lookout::apps
