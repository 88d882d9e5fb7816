#include "lookout/apps/run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "lookout/apps/new_folders.hpp"
#include "lookout/apps/run_folder.hpp"
#include "lookout/apps/run_rendering.hpp"
#include "lookout/apps/stop_signals.hpp"
#include "lookout/render/figure_file.hpp"
#include "lookout/render/video_encoder.hpp"
#include "lookout/planner/profiles.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/scenarios/scenario_writer.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/text_file.hpp"

namespace lookout::apps {

namespace {

struct RunOptions {
  std::string scenario;
  std::string planner;
  std::string out;
  std::string video;
  std::string frames;
  std::uint64_t seed = 0;
  bool has_seed = false;
  bool canonical = false;
  std::vector<std::string> sets;  // KEY=VALUE
  std::string plot_formats = "png";
  bool quiet = false;
  bool json = false;   // the summary on stdout instead of the one line
  bool force = false;  // replace an earlier run in --out
};

// A progress line on a terminal, at most a few times a second of wall time.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled && isatty(fileno(stderr))) {}
  ~Progress() { clear(); }
  // Takes the line away, before anything else is printed.
  void clear() {
    if (shown_) std::fprintf(stderr, "\r%60s\r", "");
    shown_ = false;
    enabled_ = false;
  }
  void operator()(double time, double limit) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - start_ < std::chrono::seconds(1) || now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    shown_ = true;
    std::fprintf(stderr, "\r  simulated %.1f s of at most %.0f s", time, limit);
    std::fflush(stderr);
  }

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
};

// The encoder takes the format from the name: .mp4, .webm or .gif.
void checkVideoPath(const std::string& video) {
  if (!video.empty()) (void)render::videoFormatOf(video);
}

}  // namespace

std::vector<scenarios::Override> parseSets(const std::vector<std::string>& sets, const std::string& flag) {
  std::vector<scenarios::Override> overrides;
  for (const auto& text : sets) {
    const size_t equals = text.find('=');
    if (equals == std::string::npos || equals == 0) {
      throw sim::InputError(flag, 0, text, "expected KEY=VALUE, like planner.teb.invisible_human.weight=0");
    }
    overrides.push_back({text.substr(0, equals), text.substr(equals + 1), flag, 0});
  }
  return overrides;
}

scenarios::EpisodeOptions episodeOptionsFrom(const std::string& planner, std::optional<std::uint64_t> seed,
                                             bool canonical) {
  scenarios::EpisodeOptions options;
  options.canonical = canonical;
  if (!planner.empty()) options.planner = planner;
  options.seed = seed;
  return options;
}

namespace {

int runScenario(const RunOptions& options) {
  const scenarios::Scenario scenario = scenarios::loadScenario(options.scenario, parseSets(options.sets, "--set"));
  scenarios::EpisodeOptions episode_options = episodeOptionsFrom(
      options.planner, options.has_seed ? std::optional<std::uint64_t>(options.seed) : std::nullopt, options.canonical);
  auto progress = std::make_shared<Progress>(!options.quiet && !options.json);
  episode_options.progress = [progress](double t, double limit) { (*progress)(t, limit); };

  // Ctrl-C and SIGTERM end the run at its next control step; what it wrote
  // is removed as for any failure (below) and the exit code is 130 or 143.
  StopSignals signals;
  episode_options.cancel = StopSignals::flag();
  scenarios::Episode episode(scenario, episode_options);

  const std::filesystem::path out = options.out.empty() ? std::filesystem::path("runs") / scenario.name
                                                        : std::filesystem::path(options.out);
  checkVideoPath(options.video);
  const auto formats = render::parseFigureFormats(options.plot_formats, "--plot-formats");
  if (holdsRun(out) && !options.force) {
    throw sim::InputError(out.string(), 0, "--out",
                          "holds an earlier run (summary.json, log.csv or scenario.resolved.yaml); "
                          "choose another folder, or add --force to replace that run");
  }
  // A run that fails from here on removes the folders it made.
  NewFolders created;
  created.add(out);
  if (!options.frames.empty()) created.add(options.frames);
  if (!options.video.empty()) created.add(std::filesystem::path(options.video).parent_path());
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error || !std::filesystem::is_directory(out)) {
    throw sim::InputError(out.string(), 0, "--out", "cannot create the output folder: " + error.message());
  }
  if (options.force) removeEarlierRun(out);
  const std::set<std::string> before = folderEntries(out);

  scenarios::CsvLog log((out / "log.csv").string());
  episode.addObserver(&log);
  RunRendering rendering(options.video, options.frames, formats);
  rendering.attach(episode);
  scenarios::Summary summary;
  try {
    summary = episode.run();
  } catch (const scenarios::Cancelled&) {
    progress->clear();
    std::fprintf(stderr, "interrupted: the run was stopped before its end; what it had written is removed\n");
    return StopSignals::exitCode();
  }
  progress->clear();
  sim::writeTextFile((out / "scenario.resolved.yaml").string(),
                     scenarios::writeScenarioYaml(scenarios::resolveScenario(scenario, episode_options)));
  rendering.writePlots(out.string());
  // The summary last, listing what the run added to the folder.
  for (const auto& name : folderEntries(out)) {
    if (!before.count(name)) summary.files.push_back(name);
  }
  summary.files.push_back("summary.json");
  scenarios::writeSummaryJson(summary, (out / "summary.json").string());
  created.keep();

  if (options.json) {
    std::fputs(scenarios::summaryJson(summary).c_str(), stdout);
  } else if (!options.quiet) {
    std::printf("%s\n", scenarios::summaryLine(summary).c_str());
    std::printf("  wrote %s (summary.json, log.csv, scenario.resolved.yaml, figures path, distance, speed)\n",
                out.string().c_str());
    if (!options.video.empty()) std::printf("  wrote %s\n", options.video.c_str());
    if (!options.frames.empty()) std::printf("  wrote frames into %s\n", options.frames.c_str());
  }
  return 0;
}

}  // namespace

void addRunCommand(CLI::App& app, CommandAction& action) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "Run one episode of a scenario");
  command->add_option("scenario", options->scenario, "Scenario file (YAML)")->required();
  std::string profiles;
  for (const auto& name : planner::plannerProfileNames()) profiles += (profiles.empty() ? "" : ", ") + name;
  command->add_option("--planner", options->planner, "Planner profile, overriding the scenario's: " + profiles);
  // CLI11 alone reads -1 as 2^64 - 1 and saturates a longer number.
  const CLI::Validator whole_seed(
      [](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 19 && text.find_first_not_of("0123456789") == std::string::npos;
        return digits ? "" : "'" + text + "' is not a seed (a whole number, 0 to 10^19)";
      },
      "SEED");
  CLI::Option* seed =
      command->add_option("--seed", options->seed, "Seed of the episode's random generator")->check(whole_seed);
  command->add_option("--out", options->out, "Output folder (default runs/SCENARIO_NAME)");
  command->add_option("--video", options->video, "Write a video of the run: FILE.mp4 (H.264), .webm (VP9) or .gif");
  command->add_option("--frames", options->frames, "Write PNG frames into this folder, indexed by frames.csv");
  command->add_option("--plot-formats", options->plot_formats,
                      "Formats of the figures path, distance and speed: png (default), svg, pdf, or several as png,pdf");
  command->add_flag("--canonical", options->canonical,
                    "Run the scenario as written: no variation drawn from the seed (as `variation: none`)");
  command->add_option("--set", options->sets,
                      "Set a scenario key, KEY=VALUE with a dotted key (planner.teb.invisible_human.weight=0); "
                      "repeatable");
  command->add_flag("--quiet", options->quiet, "Print nothing but errors");
  command->add_flag("--json", options->json, "Print summary.json to stdout instead of the one-line summary");
  command->add_flag("--force", options->force,
                    "Replace an earlier run in --out (its files are removed first; other files stay)");
  command->callback([options, seed, &action] {
    options->has_seed = seed->count() > 0;
    action = [options] { return runScenario(*options); };
  });
}

}  // namespace lookout::apps
