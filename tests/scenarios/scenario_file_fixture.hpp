#pragma once
// A valid scenario text for loader tests (the temporary folder is the
// shared tests/fixtures/ one).

#include <string>

#include "fixtures/temp_dir.hpp"

namespace lookout::scenarios::testing {

using ::lookout::testing::readFile;
using ::lookout::testing::TempDir;

// A small valid scenario: a 4 x 3 m box room, the robot from (0.8, 1.5) to (3.2, 1.5).
std::string validScenario();

}  // namespace lookout::scenarios::testing
