// The run variation drawn from the seed: the draws stay within the declared
// ranges, the same seed draws the same, `variation: none` and `canonical`
// run the scenario as written, and every built-in scenario's log changes
// with the seed and repeats with it.

#include "lookout/scenarios/variation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "lookout/agents/human_checks.hpp"
#include "lookout/agents/triggers/robot_crosses.hpp"
#include "lookout/agents/triggers/robot_within.hpp"
#include "fixtures/scenario_texts.hpp"
#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {
namespace {

using testing::TempDir;
using testing::validScenario;

std::string library(const std::string& name) {
  return std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/" + name + ".yaml";
}

using testing::readFile;

// The valid 4 x 3 m room with a variation block appended; the human 'a'
// starts at (2.0, 0.6) with a robot_within trigger of 3 m.
Scenario roomWith(const TempDir& dir, const std::string& variation) {
  std::string text = validScenario();
  text.replace(text.find("    route: [[2.0, 2.4]]\n"), 24,
               "    route: [[2.0, 2.4]]\n    trigger: {robot_within: 3.0}\n");
  return loadScenario(dir.write("varied.yaml", text + variation));
}

struct Placed {
  Scenario scenario;
  sim::DistanceField field;
};

Placed drawn(const Scenario& scenario, std::uint64_t seed) {
  const StaticMap map = buildStaticMap(scenario);
  Placed p{scenario, sim::DistanceField(map.grid)};
  sim::Rng rng(seed);
  applyVariation(p.scenario, p.field, rng);
  return p;
}

TEST(Variation, NoBlockAndNoneDrawNothing) {
  TempDir dir;
  EXPECT_FALSE(roomWith(dir, "").variation.enabled);
  const Scenario none = roomWith(dir, "variation: none\n");
  EXPECT_FALSE(none.variation.enabled);
  const Placed p = drawn(none, 7);
  EXPECT_EQ(p.scenario.humans[0].start, none.humans[0].start);
  EXPECT_EQ(p.scenario.robot.start.x, none.robot.start.x);
}

TEST(Variation, DrawsStayInTheirRangesAndClearOfWalls) {
  TempDir dir;
  const Scenario scenario = roomWith(dir, R"(variation:
  robot: {start_radius: 0.2, start_yaw_deg: 10}
  humans: {start_radius: 0.4, speed: 0.2, trigger_distance: 0.5, relaxation_time: 0.1, robot_strength: 1.0}
  sensors: {tracker_position_noise_stddev: 0.03, lidar_dropout_probability: 0.02}
)");
  const agents::HumanConfig& written = scenario.humans[0];
  bool moved = false;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const Placed p = drawn(scenario, seed);
    const agents::HumanConfig& h = p.scenario.humans[0];
    // The human's disc: within 0.4 m of (2.0, 0.6), and its 0.3 m body clear
    // of the lower wall's face at y = 0 (so y >= 0.3 up to a cell).
    EXPECT_LE((h.start - written.start).norm(), 0.4 + 1e-12);
    EXPECT_GE(p.field.clearance(h.start), h.radius);
    EXPECT_GE(h.start.y(), 0.3 - 0.05);
    EXPECT_GE(h.preferred_speed, 1.3 - 0.2 - 1e-12);
    EXPECT_LE(h.preferred_speed, 1.3 + 0.2 + 1e-12);
    ASSERT_NE(h.trigger.as<agents::RobotWithin>(), nullptr);
    const double distance = h.trigger.as<agents::RobotWithin>()->params().distance_m;
    EXPECT_GE(distance, 2.5 - 1e-12);
    EXPECT_LE(distance, 3.5 + 1e-12);
    EXPECT_NEAR(h.social.relaxation_time, 0.5, 0.1 + 1e-12);
    EXPECT_NEAR(h.social.robot_strength, 3.0, 1.0 + 1e-12);
    const sim::Pose2& r = p.scenario.robot.start;
    EXPECT_LE(std::hypot(r.x - 0.8, r.y - 1.5), 0.2 + 1e-12);
    EXPECT_LE(std::abs(r.yaw), 10.0 * sim::kPi / 180.0 + 1e-12);
    EXPECT_EQ(p.scenario.robot.perception.tracker.position_noise_stddev, 0.03);
    EXPECT_EQ(p.scenario.robot.perception.lidar.dropout_probability, 0.02);
    moved = moved || (h.start - written.start).norm() > 0.05;
  }
  EXPECT_TRUE(moved);
}

TEST(Variation, AVariedSpeedStaysWithinTheSpeedRule) {
  // 4.9 m/s +- 2: the draw is clamped to the human field list's 5 m/s, so
  // the crowd's check (the same rule) accepts every varied human.
  TempDir dir;
  std::string text = validScenario();
  text.replace(text.find("    route: [[2.0, 2.4]]\n"), 24, "    route: [[2.0, 2.4]]\n    speed: 4.9\n");
  const Scenario scenario = loadScenario(dir.write("fast.yaml", text + "variation: {humans: {speed: 2.0}}\n"));
  bool capped = false;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Placed p = drawn(scenario, seed);
    const double speed = p.scenario.humans[0].preferred_speed;
    EXPECT_GE(speed, 2.9 - 1e-12);
    EXPECT_LE(speed, 5.0);
    capped = capped || speed == 5.0;
    EXPECT_NO_THROW(agents::checkHuman(p.scenario.humans[0], 0, p.field));
  }
  EXPECT_TRUE(capped);  // about half the draws land above 5
}

TEST(Variation, TheSameSeedDrawsTheSameAndAnotherSeedOther) {
  TempDir dir;
  const Scenario scenario = roomWith(dir, "variation: {humans: {start_radius: 0.3, speed: 0.2}}\n");
  const Placed a = drawn(scenario, 3), b = drawn(scenario, 3), c = drawn(scenario, 4);
  EXPECT_EQ(a.scenario.humans[0].start, b.scenario.humans[0].start);
  EXPECT_EQ(a.scenario.humans[0].preferred_speed, b.scenario.humans[0].preferred_speed);
  EXPECT_NE(a.scenario.humans[0].start, c.scenario.humans[0].start);
}

TEST(Variation, ACrossingLineIsShiftedAlongItsNormal) {
  // The door's line x = 4.5 from (4.5, 0.2) to (4.5, 5.8): its unit normal is
  // (-1, 0), so a shift keeps both ends' y and moves x within 4.5 -+ 0.3.
  Scenario scenario = loadScenario(library("door"));
  scenario.variation.robot = {};
  scenario.variation.humans = {};
  scenario.variation.humans.trigger_distance = 0.3;
  bool shifted = false;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Placed p = drawn(scenario, seed);
    ASSERT_NE(p.scenario.humans[0].trigger.as<agents::RobotCrosses>(), nullptr);
    const sim::Segment& line = p.scenario.humans[0].trigger.as<agents::RobotCrosses>()->params().line;
    EXPECT_DOUBLE_EQ(line.a.y(), 0.2);
    EXPECT_DOUBLE_EQ(line.b.y(), 5.8);
    EXPECT_DOUBLE_EQ(line.a.x(), line.b.x());
    EXPECT_NEAR(line.a.x(), 4.5, 0.3 + 1e-12);
    shifted = shifted || std::abs(line.a.x() - 4.5) > 0.01;
  }
  EXPECT_TRUE(shifted);
}

TEST(Variation, NoClearStartInTheDiscIsBadInputAtTheBlocksLine) {
  // The human's start disc is all wall but 1/7854 of it (see the fixture).
  TempDir dir;
  const std::string file = dir.write("cells.yaml", lookout::testing::unplaceableHumanScenario());
  const Scenario scenario = loadScenario(file);
  try {
    drawn(scenario, 1);
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_EQ(e.line(), 17);
    EXPECT_NE(e.rule().find("h0"), std::string::npos) << e.what();
  }
}

TEST(Variation, BadBlocksNameTheirLine) {
  TempDir dir;
  const auto error = [&](const std::string& block) {
    try {
      roomWith(dir, block);
    } catch (const sim::InputError& e) {
      return std::to_string(e.line()) + " " + e.key();
    }
    return std::string("no error");
  };
  // validScenario() has 15 lines, the trigger adds one: the block starts at line 17.
  EXPECT_EQ(error("variation:\n  humans: {speeds: 0.2}\n"), "18 variation.humans.speeds");
  EXPECT_EQ(error("variation:\n  humans: {speed: -0.2}\n"), "18 variation.humans.speed");
  EXPECT_EQ(error("variation:\n  crowd: {}\n"), "18 variation.crowd");
  EXPECT_EQ(error("variation: sometimes\n"), "17 variation");
}

std::string logOf(const std::string& name, std::uint64_t seed, bool canonical, const TempDir& dir) {
  EpisodeOptions options;
  options.seed = seed;
  options.canonical = canonical;
  options.planner = "cohan";
  const std::string path = (dir.path() / (name + std::to_string(seed) + (canonical ? "c" : "v") + ".csv")).string();
  Episode episode(loadScenario(library(name)), options);
  CsvLog log(path);
  episode.addObserver(&log);
  episode.run();
  return readFile(path);
}

class BuiltInVariation : public ::testing::TestWithParam<const char*> {};

TEST_P(BuiltInVariation, TheSeedChangesTheLogAndTheSameSeedRepeatsIt) {
  TempDir dir;
  const std::string one = logOf(GetParam(), 1, false, dir);
  ASSERT_GT(one.size(), 1000u);
  EXPECT_EQ(one, logOf(GetParam(), 1, false, dir));
  EXPECT_NE(one, logOf(GetParam(), 2, false, dir));
  EXPECT_NE(one, logOf(GetParam(), 1, true, dir));
}

INSTANTIATE_TEST_SUITE_P(Library, BuiltInVariation, ::testing::Values("door", "corridor", "office"));

TEST(Variation, CanonicalIsTheScenarioWithVariationNone) {
  // door.yaml with its block replaced by `variation: none`, run at seed 5,
  // logs exactly what door.yaml run canonically at seed 5 logs.
  TempDir dir;
  std::string text = readFile(library("door"));
  const size_t block = text.find("\nvariation:\n") + 1;
  text.replace(block, text.find("\n\n", block) - block, "variation: none");
  const auto log = [&](const std::string& file, bool canonical) {
    EpisodeOptions options;
    options.seed = 5;
    options.canonical = canonical;
    Episode episode(loadScenario(file), options);
    const std::string path = (dir.path() / (canonical ? "canonical.csv" : "none.csv")).string();
    CsvLog csv(path);
    episode.addObserver(&csv);
    episode.run();
    return readFile(path);
  };
  const std::string none = log(dir.write("door.yaml", text), false);
  ASSERT_GT(none.size(), 1000u);
  EXPECT_EQ(none, log(library("door"), true));
}

}  // namespace
}  // namespace lookout::scenarios
