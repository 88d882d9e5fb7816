// Scenario overrides (`lookout run --set`, `lookout sweep --grid`): a dotted
// key set over the file's own value, checked by the same rules, its errors
// reported where the override was written.

#include <gtest/gtest.h>

#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {
namespace {

using testing::TempDir;
using testing::validScenario;

sim::InputError overrideError(const std::string& file, const Override& o) {
  try {
    loadScenario(file, {o});
  } catch (const sim::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << o.key << "=" << o.value;
  return sim::InputError("", 0, "", "");
}

TEST(Override, SetsAnExistingKeyAndMakesMissingBlocks) {
  TempDir dir;
  const std::string file = dir.write("room.yaml", validScenario());
  // robot.goal is written as [3.2, 1.5]; planner: is not in the file at all.
  const Scenario s = loadScenario(file, {{"robot.goal", "[3.0, 1.0]", "--set", 0},
                                         {"planner.teb.invisible_human.weight", "7.5", "--set", 0},
                                         {"simulation.seed", "9", "--set", 0}});
  EXPECT_EQ(s.robot.goal.x, 3.0);
  EXPECT_EQ(s.robot.goal.y, 1.0);
  EXPECT_EQ(s.planner.params.teb.invisible_human.weight, 7.5);
  EXPECT_EQ(s.simulation.seed, 9u);
  // Later overrides win.
  const Scenario t = loadScenario(file, {{"simulation.seed", "9", "--set", 0}, {"simulation.seed", "4", "--set", 0}});
  EXPECT_EQ(t.simulation.seed, 4u);
}

TEST(Override, ABrokenRuleIsReportedWhereTheOverrideWasWritten) {
  TempDir dir;
  const std::string file = dir.write("room.yaml", validScenario());
  sim::InputError e = overrideError(file, {"robot.radius", "-1", "sweep.yaml", 7});
  EXPECT_EQ(e.file(), "sweep.yaml");
  EXPECT_EQ(e.line(), 7);
  EXPECT_EQ(e.key(), "robot.radius");
  EXPECT_NE(e.rule().find(file), std::string::npos) << e.what();
  e = overrideError(file, {"robot.wheels", "4", "--grid", 0});
  EXPECT_EQ(e.file(), "--grid");
  EXPECT_NE(e.rule().find("unknown key"), std::string::npos) << e.what();
  // robot.start is a list, so it has no keys below it.
  e = overrideError(file, {"robot.start.x", "1", "--set", 0});
  EXPECT_EQ(e.file(), "--set");
  EXPECT_NE(e.rule().find("not a mapping"), std::string::npos) << e.what();
  e = overrideError(file, {"robot..radius", "1", "--set", 0});
  EXPECT_NE(e.rule().find("dotted"), std::string::npos) << e.what();
  e = overrideError(file, {"robot.radius", "[1, ", "--set", 0});
  EXPECT_NE(e.rule().find("not valid YAML"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace lookout::scenarios
