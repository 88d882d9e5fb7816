#pragma once
// The resolved scenario as a scenario file: every key with the value the run
// uses (the file's own, an override's, or the default), written from the
// field lists. Loading what it writes gives the same scenario, so writing
// that again gives the same text (tests/scenarios/scenario_writer_test.cpp).

#include <string>

#include "lookout/scenarios/scenario.hpp"

namespace lookout::scenarios {

// `lookout config --print`. Paths (the map file) are absolute.
std::string writeScenarioYaml(const Scenario& scenario);

// The reference of every key the field lists declare (docs/scenario-reference.md).
std::string writeScenarioReference();

}  // namespace lookout::scenarios
