// Bad scenario input that once slipped through (issue 13): keys that are
// lists or mappings, keys given twice, values without an upper bound, a
// prediction of a million poses, a crowd at one point, too deep a nesting.
// Each gives an InputError naming the file (or --set), the line and the key.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lookout/agents/human.hpp"
#include "lookout/agents/triggers/trigger_registry.hpp"
#include "lookout/perception/perception_config.hpp"
#include "lookout/planner/band/teb_config.hpp"
#include "lookout/planner/global/global_planner.hpp"
#include "lookout/planner/simple/simple_follower.hpp"
#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/scenario_field_lists.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {
namespace {

using testing::TempDir;
using testing::validScenario;

// validScenario()'s lines: 1 name, 2 map:, 3 resolution, 4 walls:, 5-8 the
// boxes, 9 robot:, 10 start, 11 goal, 12 humans:, 13 "- name: a", 14 start,
// 15 route.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = validScenario();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Loads and places `text`, expecting an InputError (any other exception
// fails the test: it would be exit 1, "internal error").
sim::InputError loadError(const TempDir& dir, const std::string& text,
                          const std::vector<Override>& overrides = {}) {
  const std::string file = dir.write("bad.yaml", text);
  try {
    const Scenario scenario = loadScenario(file, overrides);
    const StaticMap map = buildStaticMap(scenario);
    validatePlacement(scenario, sim::DistanceField(map.grid));
  } catch (const sim::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return sim::InputError("", 0, "", "");
}

sim::InputError setError(const std::string& key, const std::string& value) {
  TempDir dir;
  return loadError(dir, validScenario(), {{key, value, "--set", 0}});
}

TEST(BadScenarioInput, AKeyThatIsAListOrAMappingIsAnInputError) {
  TempDir dir;
  auto e = loadError(dir, "? [a, b]: 1\n" + validScenario());
  EXPECT_EQ(e.line(), 1);
  EXPECT_EQ(e.key(), "(top level)");
  EXPECT_EQ(e.rule(), "a key must be a plain name, not a list or a mapping");
  // Inside map: (line 3 once the key is inserted after "map:").
  e = loadError(dir, edited("map:\n", "map:\n  ? {x: 1}: 2\n"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "map");
  // As a wall's kind.
  e = loadError(dir, edited("    - box: {center: [2, -0.1], size: [4.4, 0.2]}\n", "    - {[box]: 1}\n"));
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.key(), "map.walls[0]");
}

TEST(BadScenarioInput, AKeyGivenTwiceIsAnInputErrorAtTheSecond) {
  TempDir dir;
  // The 15-line file, then "name: again" on line 16.
  auto e = loadError(dir, validScenario() + "name: again\n");
  EXPECT_EQ(e.line(), 16);
  EXPECT_EQ(e.key(), "name");
  EXPECT_EQ(e.rule(), "key given twice");
  e = loadError(dir, edited("  goal: [3.2, 1.5]\n", "  goal: [3.2, 1.5]\n  goal: [3.0, 1.5]\n"));
  EXPECT_EQ(e.line(), 12);
  EXPECT_EQ(e.key(), "robot.goal");
  e = loadError(dir, edited("    start: [2.0, 0.6]\n", "    start: [2.0, 0.6]\n    start: [2.5, 0.6]\n"));
  EXPECT_EQ(e.line(), 15);
  EXPECT_EQ(e.key(), "humans[0].start");
}

TEST(BadScenarioInput, APredictionHorizonOf1e300IsRefused) {
  // Once a float-to-int overflow in the tracker's reserve(): exit 1.
  const auto e = setError("perception.tracker.prediction_horizon", "1e300");
  EXPECT_EQ(e.file(), "--set");
  EXPECT_EQ(e.key(), "perception.tracker.prediction_horizon");
  EXPECT_NE(e.rule().find("must be between 0 and 60, got 1e+300"), std::string::npos) << e.rule();
}

TEST(BadScenarioInput, TooManyStepsAreRefusedBeforeTheRun) {
  // 60 s / 0.001 s = 60000 predicted poses per track, every cycle.
  TempDir dir;
  auto e = loadError(dir, validScenario() + "perception:\n  tracker: {prediction_horizon: 60, prediction_dt: 0.001}\n");
  EXPECT_EQ(e.key(), "perception.tracker.prediction_horizon");
  EXPECT_EQ(e.rule(), "must be at most 1000 prediction_dt steps");
  // 86400 s / 1e-4 s = 8.64e8 physics steps: a run of days.
  e = loadError(dir, validScenario() + "simulation: {time_step: 0.0001, time_limit: 86400}\n");
  EXPECT_EQ(e.key(), "simulation.time_limit");
  EXPECT_NE(e.rule().find("at most 10000000 physics steps"), std::string::npos) << e.rule();
  // The simple planner's 2 s trajectory at 0.001 s: 2000 poses.
  e = setError("planner.simple.plan_dt", "0.001");
  EXPECT_EQ(e.key(), "planner.simple.plan_horizon");
  EXPECT_EQ(e.rule(), "must be at most 1000 plan_dt steps");
}

TEST(BadScenarioInput, PhysicalValuesHaveAnUpperBound) {
  for (const char* key : {"robot.limits.max_forward", "robot.limits.max_linear_accel", "robot.goal_tolerance",
                          "robot.sensors.lidar.range_max", "robot.sensors.map_scan.range_max",
                          "planner.simple.plan_horizon", "render.follow_extent", "planner.teb.band.goal_tolerance"}) {
    const auto e = setError(key, "1e300");
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(e.rule().find("got 1e+300"), std::string::npos) << e.what();
  }
}

// Every number in every list has a finite upper end, except where the list
// says in so many words that infinity means "no limit" (a closed end at inf).
void expectBounded(const sim::FieldList& list, const std::string& prefix) {
  for (const sim::FieldSpec& spec : list.fields()) {
    using sim::FieldKind;
    if (spec.kind == FieldKind::Block) {
      expectBounded(*spec.block, prefix + spec.key + ".");
      continue;
    }
    if (spec.kind != FieldKind::Number && spec.kind != FieldKind::Angle && spec.kind != FieldKind::Integer &&
        spec.kind != FieldKind::OptionalNumber) {
      continue;
    }
    const bool no_limit_by_infinity = std::isinf(spec.range.max) && !spec.range.max_open;
    EXPECT_TRUE(std::isfinite(spec.range.max) || no_limit_by_infinity)
        << prefix << spec.key << " has no upper bound (" << spec.range.text() << ")";
    EXPECT_TRUE(std::isfinite(spec.range.min)) << prefix << spec.key << " has no lower bound";
  }
}

TEST(BadScenarioInput, EveryNumberInTheFieldListsIsBounded) {
  expectBounded(mapFields(), "map.");
  expectBounded(robotFields(), "robot.");
  expectBounded(perception::sensorFields(), "robot.sensors.");
  expectBounded(perception::perceptionFields(), "perception.");
  expectBounded(agents::humanFields(), "humans[].");
  for (const auto& entry : agents::triggerRegistry()) {
    expectBounded(entry.make().kind().fields(), "humans[].trigger.");
  }
  expectBounded(planner::globalPlannerFields(), "planner.global.");
  expectBounded(planner::simpleFollowerFields(), "planner.simple.");
  expectBounded(planner::tebConfigFields(), "planner.teb.");
  expectBounded(simulationFields(), "simulation.");
  expectBounded(variationFields(), "variation.");
  expectBounded(renderFields(), "render.");
}

TEST(BadScenarioInput, TooManyHumansAreRefusedAtTheFirstOneTooMany) {
  // 201 humans, 3 lines each after the 12 of the file's head: the 201st
  // (humans[200]) starts on line 13 + 200 * 3 = 613.
  std::string text = validScenario().substr(0, validScenario().find("  - name: a"));
  for (int i = 0; i < 201; ++i) text += "  - name: p" + std::to_string(i) + "\n    start: [2, 1]\n    speed: 1\n";
  TempDir dir;
  const auto e = loadError(dir, text);
  EXPECT_EQ(e.line(), 613);
  EXPECT_EQ(e.key(), "humans[200]");
  EXPECT_EQ(e.rule(), "at most 200 humans in one scenario");
}

TEST(BadScenarioInput, PeopleWhoStartOverlappingAreRefused) {
  TempDir dir;
  // b at (2.4, 0.6), a at (2.0, 0.6): centres 0.4 m apart, radii 0.3 + 0.3.
  auto e = loadError(dir, validScenario() + "  - name: b\n    start: [2.4, 0.6]\n");
  EXPECT_EQ(e.line(), 17);
  EXPECT_EQ(e.key(), "humans[1].start");
  EXPECT_EQ(e.rule(), "human 'b' starts overlapping human 'a' (centres 0.4 m apart, radii 0.3 m and 0.3 m)");
  // c at (1.2, 1.5), the robot at (0.8, 1.5): 0.4 m < 0.3 + 0.34.
  e = loadError(dir, validScenario() + "  - name: c\n    start: [1.2, 1.5]\n");
  EXPECT_EQ(e.key(), "humans[1].start");
  EXPECT_NE(e.rule().find("starts overlapping the robot"), std::string::npos) << e.rule();
  // d at (2.6, 0.6): 0.6 m apart, just touching, is allowed.
  const std::string file = dir.write("ok.yaml", validScenario() + "  - name: d\n    start: [2.6, 0.6]\n");
  const Scenario scenario = loadScenario(file);
  EXPECT_NO_THROW(validatePlacement(scenario, sim::DistanceField(buildStaticMap(scenario).grid)));
}

TEST(BadScenarioInput, TooDeepANestingSaysSo) {
  // yaml-cpp's own message is "bad file".
  TempDir dir;
  const auto e = loadError(dir, validScenario() + "deep: " + std::string(2100, '[') + std::string(2100, ']') + "\n");
  EXPECT_NE(e.rule().find("nested more than 2000 levels deep"), std::string::npos) << e.rule();
}

}  // namespace
}  // namespace lookout::scenarios
