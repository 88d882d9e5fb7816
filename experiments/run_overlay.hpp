#pragma once
// `lookout plot RUN_DIR...`: the robot paths of several finished runs over
// their map, one figure. Each run folder gives log.csv (the path), its
// summary.json (the label: planner and seed) and the map through
// scenario.resolved.yaml, or through --scenario for runs written before that
// file existed. Runs on different maps are refused.

#include <string>
#include <vector>

namespace lookout::experiments {

struct RunOverlayOptions {
  std::vector<std::string> run_dirs;
  std::string scenario;  // --scenario: the map for runs without scenario.resolved.yaml
  std::string out = "paths.png";
};

// Writes the figure and returns its path. Throws sim::InputError naming the
// folder or file and the rule: a missing or unreadable log.csv or
// summary.json, no scenario to take the map from, runs on different maps,
// an --out that is not .png, .svg or .pdf.
std::string writeRunOverlay(const RunOverlayOptions& options);

}  // namespace lookout::experiments
