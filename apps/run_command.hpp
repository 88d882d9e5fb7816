#pragma once
// `lookout run SCENARIO [--planner NAME] [--seed N] [--canonical] [--set K=V]...
// [--out DIR] [--video FILE] [--frames DIR] [--quiet]`: runs one episode,
// writes DIR/summary.json, DIR/log.csv and the plots, and prints a one-line
// summary.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lookout/apps/command.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"

namespace lookout::apps {

void addRunCommand(CLI::App& app, CommandAction& action);

// KEY=VALUE texts as scenario overrides; errors name `flag`.
std::vector<scenarios::Override> parseSets(const std::vector<std::string>& sets, const std::string& flag);

// The episode options of `--planner` (empty: the scenario's), `--seed` and
// `--canonical`; run and inspect read them alike, so that the same flags
// give the same run.
scenarios::EpisodeOptions episodeOptionsFrom(const std::string& planner, std::optional<std::uint64_t> seed,
                                             bool canonical);

}  // namespace lookout::apps
