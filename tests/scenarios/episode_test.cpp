// Episodes end to end: the built-in scenarios run to the goal with the
// `simple` planner, the end rules fire, and a run replays bit for bit.

#include "lookout/scenarios/episode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {
namespace {

using testing::TempDir;

std::string library(const std::string& name) {
  return std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/" + name + ".yaml";
}

using testing::readFile;

// Runs a scenario and returns its summary; the log goes to `log_path` when given.
Summary runScenario(const Scenario& scenario, const std::string& log_path = "",
                    const EpisodeOptions& options = {}) {
  Episode episode(scenario, options);
  std::unique_ptr<CsvLog> log;
  if (!log_path.empty()) {
    log = std::make_unique<CsvLog>(log_path);
    episode.addObserver(log.get());
  }
  return episode.run();
}

TEST(Episode, DoorIsCrossedWithSimplePlannerWithoutCollision) {
  const Summary s = runScenario(loadScenario(library("door")));
  EXPECT_TRUE(s.reached_goal);
  EXPECT_EQ(s.end_reason, EndReason::Goal);
  EXPECT_EQ(s.contacts.robot_wall, 0);
  EXPECT_EQ(s.contacts.robot_human, 0);
  // The straight line from (1.5, 3) to (10.5, 3) is 9 m; the goal tolerance is 0.3 m,
  // so the path is at least 8.7 m, and a detour of more than 2 m would be a bad path.
  EXPECT_GT(s.path_length_m, 8.7);
  EXPECT_LT(s.path_length_m, 11.0);
  // 8.7 m at 0.7 m/s is 12.4 s: no faster is possible.
  EXPECT_GT(s.time_to_goal_s, 12.4);
  EXPECT_LE(s.max_speed, 0.7 + 1e-6);
  EXPECT_TRUE(std::isfinite(s.min_human_distance_m));
  EXPECT_NEAR(s.min_human_clearance_m, s.min_human_distance_m - 0.34 - 0.3, 1e-9);
}

// A profile that does not read the detectors runs the same with them off:
// the map scan they read draws no noise, so the generator's draws, the
// robot's path and the people's are the same; only the log's detector
// columns differ. The L-corner's person rounds the blind corner, where the
// detectors place invisible humans (seed 4, cohan and simple).
TEST(Episode, SwitchingTheDetectorsOffChangesOnlyTheirColumns) {
  for (const char* profile : {"simple", "cohan"}) {
    Scenario with = loadScenario(library("l_corner"));
    Scenario without = with;
    without.robot.perception.enable_invisible = false;
    EpisodeOptions options;
    options.planner = profile;
    options.seed = 4;
    Episode a(with, options);
    Episode b(without, options);
    a.start();
    b.start();
    int steps = 0, detected = 0;
    while (!a.ended() && !b.ended()) {
      const StepRecord& ra = a.sensedStep();
      const StepRecord& rb = b.sensedStep();
      ASSERT_EQ(ra.robot.x, rb.robot.x) << profile << " at " << ra.time;
      ASSERT_EQ(ra.robot.y, rb.robot.y) << profile << " at " << ra.time;
      ASSERT_EQ(ra.humans.size(), rb.humans.size());
      ASSERT_EQ(ra.humans[0].position, rb.humans[0].position) << profile << " at " << ra.time;
      EXPECT_TRUE(rb.perception.invisible_humans.empty());
      EXPECT_TRUE(rb.perception.map_scan.ranges.empty());
      if (!ra.perception.invisible_humans.empty()) ++detected;
      a.step();
      b.step();
      ++steps;
    }
    EXPECT_TRUE(a.ended() && b.ended()) << profile;
    EXPECT_GT(steps, 200) << profile;     // the corner takes the robot 30 s and more
    EXPECT_GT(detected, 20) << profile;   // and the run with the detectors found the corner
  }
}

TEST(Episode, CorridorIsPassedWithSimplePlannerWithoutCollision) {
  const Summary s = runScenario(loadScenario(library("corridor")));
  EXPECT_TRUE(s.reached_goal);
  EXPECT_EQ(s.contacts.robot_wall, 0);
  EXPECT_EQ(s.contacts.robot_human, 0);
  // The human steps out of the doorway about 2 m ahead of the robot, which
  // first comes within 2.5 m of it at the trigger: the distance drops below
  // that, but they never touch (0.34 + 0.3 = 0.64 m).
  EXPECT_LT(s.min_human_distance_m, 2.0);
  EXPECT_GT(s.min_human_distance_m, 0.64);
}

TEST(Episode, OfficeFromARosMapFileIsCrossedWithoutCollision) {
  // The map comes from scenarios/maps/office.yaml (a PGM), so the world's
  // walls are the merged grid cells. Start (3.5, 2) to goal (13.3, 8): at least
  // the straight 11.5 m less the 0.3 m tolerance, and through two doors and
  // the corridor about 16 m. Run as written. (With the file's variation the
  // simple planner touched a door jamb at some seeds, 3 of seeds 1-8, until
  // its admissible speed: library_test.cpp holds seeds 3, 6 and 7 clear.)
  EpisodeOptions canonical;
  canonical.canonical = true;
  const Summary s = runScenario(loadScenario(library("office")), "", canonical);
  EXPECT_TRUE(s.reached_goal);
  EXPECT_EQ(s.contacts.robot_wall, 0);
  EXPECT_EQ(s.contacts.robot_human, 0);
  EXPECT_GT(s.path_length_m, 11.2);
  EXPECT_LT(s.path_length_m, 20.0);
  ASSERT_EQ(s.humans.size(), 2u);
  EXPECT_EQ(s.humans[1].name, "crossing");
}

TEST(Episode, TimeLimitEndsTheRun) {
  Scenario scenario = loadScenario(library("door"));
  scenario.simulation.time_limit = 2.0;
  const Summary s = runScenario(scenario);
  EXPECT_FALSE(s.reached_goal);
  EXPECT_EQ(s.end_reason, EndReason::TimeLimit);
  EXPECT_NEAR(s.sim_time_s, 2.0, 1e-9);
  // records at t = 0, 0.1, ..., 2.0
  EXPECT_EQ(s.steps, 21);
}

TEST(Episode, HumanCollisionRuleEndsTheRun) {
  // A human walks straight at the robot standing in a box room (robot stopped by a
  // goal it already stands on would end the run at once, so the goal is far away
  // and the robot's speed is tiny).
  TempDir dir;
  Scenario scenario = loadScenario(dir.write("bump.yaml", testing::validScenario()));
  scenario.humans[0].start = {3.2, 1.5};
  scenario.humans[0].route = {{{0.5, 1.5}, 0.0}};
  scenario.humans[0].social.robot_strength = 0.0;  // it does not avoid the robot
  scenario.robot.limits.max_forward = 0.01;
  scenario.simulation.end_on_collision = CollisionRule::Human;
  const Summary s = runScenario(scenario);
  EXPECT_EQ(s.end_reason, EndReason::Collision);
  EXPECT_GE(s.contacts.robot_human, 1);
  // They meet when 2.4 m - 0.64 m = 1.76 m is covered at about 1.3 m/s: near 1.4 s.
  EXPECT_GT(s.sim_time_s, 1.0);
  EXPECT_LT(s.sim_time_s, 2.5);
}

TEST(Episode, SameScenarioAndSeedGiveTheSameLog) {
  TempDir dir;
  const Scenario scenario = loadScenario(library("corridor"));
  runScenario(scenario, (dir.path() / "a.csv").string());
  runScenario(scenario, (dir.path() / "b.csv").string());
  const std::string a = readFile((dir.path() / "a.csv").string());
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, readFile((dir.path() / "b.csv").string()));
}

TEST(Episode, PlannerOverrideAndSeedAreUsed) {
  EpisodeOptions options;
  options.seed = 42;
  options.planner = "simple";
  Scenario scenario = loadScenario(library("door"));
  scenario.simulation.time_limit = 0.5;
  const Summary s = runScenario(scenario, "", options);
  EXPECT_EQ(s.seed, 42u);
  EXPECT_EQ(s.planner, "simple");
}

// A host program's planner, registered by name, drives an episode like a
// built-in: it is given the scenario's robot (here: it only stands still).
class StandStill : public planner::LocalPlanner {
 public:
  planner::LocalPlannerOutput plan(const planner::LocalPlannerInput&) override { return {}; }
  std::string name() const override { return "stand-still"; }
};

TEST(Episode, ARegisteredPlannerProfileRunsAnEpisode) {
  static double radius_seen = 0.0;
  planner::registerPlannerProfile(
      "stand-still", "does not move",
      [](const planner::PlannerParams&, const sim::RobotDescription& robot) -> std::unique_ptr<planner::LocalPlanner> {
        radius_seen = robot.radius;
        return std::make_unique<StandStill>();
      });
  EpisodeOptions options;
  options.planner = "stand-still";
  Scenario scenario = loadScenario(library("door"));
  scenario.robot.radius = 0.3;
  scenario.simulation.time_limit = 0.5;
  const Summary s = runScenario(scenario, "", options);
  EXPECT_EQ(s.planner, "stand-still");
  EXPECT_EQ(s.end_reason, EndReason::TimeLimit);
  EXPECT_DOUBLE_EQ(radius_seen, 0.3);
  EXPECT_NEAR(s.path_length_m, 0.0, 1e-9);
}

// What a registered planner is given is what the built-ins are given. At the
// door's first step (t = 0): the lidar's scan, whole (the default 721 rays;
// the door scenario does not change them), the global path ahead ending at
// the goal, the distance field, the goal itself.
class RecordFirstInput : public planner::LocalPlanner {
 public:
  explicit RecordFirstInput(std::vector<std::string>* seen) : seen_(seen) {}
  planner::LocalPlannerOutput plan(const planner::LocalPlannerInput& input) override {
    if (seen_->empty()) {
      seen_->push_back("scan " + std::to_string(input.perception != nullptr ? input.perception->full_scan.ranges.size() : 0));
      seen_->push_back("field " + std::string(input.field != nullptr ? "yes" : "no"));
      const bool ends_at_goal = input.global_path != nullptr && !input.global_path->empty() &&
                                (input.global_path->back() - input.goal.position()).norm() < 0.1;
      seen_->push_back("path to goal " + std::string(ends_at_goal ? "yes" : "no"));
    }
    return {};
  }
  std::string name() const override { return "record-first-input"; }

 private:
  std::vector<std::string>* seen_;
};

TEST(Episode, ARegisteredPlannerIsGivenTheScanThePathAndTheField) {
  static std::vector<std::string> seen;
  planner::registerPlannerProfile(
      "record-first-input", "records what it is given",
      [](const planner::PlannerParams&, const sim::RobotDescription&) -> std::unique_ptr<planner::LocalPlanner> {
        return std::make_unique<RecordFirstInput>(&seen);
      });
  EpisodeOptions options;
  options.planner = "record-first-input";
  Scenario scenario = loadScenario(library("door"));
  scenario.simulation.time_limit = 0.2;
  runScenario(scenario, "", options);
  EXPECT_EQ(seen, (std::vector<std::string>{"scan 721", "field yes", "path to goal yes"}));
}

TEST(Episode, UnknownPlannerOverrideIsBadInput) {
  EpisodeOptions options;
  options.planner = "teleport";
  EXPECT_THROW(Episode(loadScenario(library("door")), options), sim::InputError);
}

}  // namespace
}  // namespace lookout::scenarios
