// The band planner's profiles on the built-in scenarios, whole episodes:
// every profile reaches the goal of each built-in scenario with no
// collision; in the door scenario cohan-invisible goes through the doorway
// (the invisible-human constraint must not freeze it, the problem of the
// paper's section III-A: Pass Through switches the cost off and caps the
// speed); in the corridor, cohan keeps the human who steps out farther than
// smb does, and cohan-invisible farther than cohan (the paper's Table III).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"

namespace lookout::scenarios {
namespace {

std::string library(const std::string& name) {
  return std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/" + name + ".yaml";
}

// What the episode's steps show: the y where the robot crossed the dividing
// wall's line x = 6, whether Pass Through was used, and the longest standstill.
class DoorWatch : public EpisodeObserver {
 public:
  void step(const StepRecord& r) override {
    if (has_last_ && last_.x < 6.0 && r.robot.x >= 6.0) {
      crossing_y = last_.y + (r.robot.y - last_.y) * (6.0 - last_.x) / (r.robot.x - last_.x);
    }
    if (r.mode == planner::PlannerMode::PassThrough) pass_through = true;
    const double speed = std::abs(r.twist.v);
    still_for = speed < 0.02 ? still_for + 0.1 : 0.0;
    longest_still = std::max(longest_still, still_for);
    last_ = r.robot;
    has_last_ = true;
  }
  double crossing_y = std::numeric_limits<double>::quiet_NaN();
  bool pass_through = false;
  double longest_still = 0.0;

 private:
  double still_for = 0.0;
  sim::Pose2 last_;
  bool has_last_ = false;
};

// Where the robot first went into Pass Through, and its speed at the first
// step the human is in the corridor (its centre below the doorway's wall line
// y = 2.6).
class EmergenceWatch : public EpisodeObserver {
 public:
  void step(const StepRecord& r) override {
    if (r.mode == planner::PlannerMode::PassThrough && std::isnan(pass_through_x)) pass_through_x = r.robot.x;
    if (std::isnan(speed_at_emergence) && r.humans.at(0).position.y() < 2.6) {
      speed_at_emergence = std::abs(r.twist.v);
    }
  }
  double pass_through_x = std::numeric_limits<double>::quiet_NaN();
  double speed_at_emergence = std::numeric_limits<double>::quiet_NaN();
};

// The scenarios as written (canonical): the figures below were measured on them.
Summary run(const Scenario& scenario, const std::string& profile, EpisodeObserver* observer = nullptr) {
  EpisodeOptions options;
  options.planner = profile;
  options.canonical = true;
  Episode episode(scenario, options);
  if (observer != nullptr) episode.addObserver(observer);
  return episode.run();
}

Summary run(const std::string& scenario, const std::string& profile, EpisodeObserver* observer = nullptr) {
  return run(loadScenario(library(scenario)), profile, observer);
}

// A built-in scenario with passage detection off (no triangle fits, no wall
// passage within 1 mm), so that Pass Through never comes, and the
// invisible-human cost's "stopping" formulation.
Scenario stoppingWithoutPassages(const std::string& name) {
  Scenario scenario = loadScenario(library(name));
  scenario.robot.perception.passage.wall_max_distance = 0.001;
  scenario.robot.perception.passage.min_side = 0.0;
  scenario.robot.perception.passage.max_side = 0.001;
  scenario.planner.params.teb.invisible_human.formulation = planner::InvisibleHumanFormulation::Stopping;
  return scenario;
}

TEST(TebScenariosTest, CohanInvisibleGoesThroughTheDoorWithoutFreezing) {
  // The doorway spans y in [2.4, 3.6]: the robot (r = 0.34) crosses x = 6
  // with its centre in [2.74, 3.26]. The two invisible humans at the door
  // posts make a door passage: Pass Through, at most 0.3 m/s, until 3 s
  // after the last detection. Under the 60 s limit, no standstill of 2 s.
  DoorWatch watch;
  const Summary s = run("door", "cohan-invisible", &watch);
  EXPECT_TRUE(s.reached_goal) << endReasonName(s.end_reason);
  EXPECT_EQ(s.contacts.robot_human, 0);
  EXPECT_EQ(s.contacts.robot_wall, 0);
  EXPECT_EQ(s.planner_failures, 0);
  EXPECT_TRUE(watch.pass_through);
  ASSERT_FALSE(std::isnan(watch.crossing_y)) << "never crossed the dividing wall";
  EXPECT_GE(watch.crossing_y, 2.74);
  EXPECT_LE(watch.crossing_y, 3.26);
  EXPECT_LT(watch.longest_still, 2.0);
  EXPECT_LE(s.max_speed, 0.7 + 1e-6);
}

class EveryProfile : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

TEST_P(EveryProfile, ReachesTheGoalWithNoCollision) {
  const auto& [scenario, profile] = GetParam();
  const Summary s = run(scenario, profile);
  EXPECT_TRUE(s.reached_goal) << endReasonName(s.end_reason);
  EXPECT_EQ(s.contacts.robot_human, 0);
  EXPECT_EQ(s.contacts.robot_wall, 0);
  RecordProperty("min_human_distance_m", std::to_string(s.min_human_distance_m));
  RecordProperty("planner_ms_median", std::to_string(s.planner_ms_median));
  std::printf("%s %s: min_human_distance_m %.3f, time_to_goal_s %.1f, failures %d\n", scenario.c_str(),
              profile.c_str(), s.min_human_distance_m, s.time_to_goal_s, s.planner_failures);
}

INSTANTIATE_TEST_SUITE_P(
    BuiltIn, EveryProfile,
    ::testing::Combine(::testing::Values("door", "corridor", "office"),
                       ::testing::Values("smb", "cohan", "cohan-invisible")),
    [](const auto& info) {
      std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param);
      for (char& c : name) {
        if (c == '-') c = '_';
      }
      return name;
    });

TEST(TebScenariosTest, InTheCorridorHumanAwarenessKeepsTheEmergingHumanFarther) {
  // corridor.yaml: the human steps out of the side door about 2 m ahead of the
  // robot and walks away along the corridor. The paper's Table III ordering,
  // smb < cohan < cohan-invisible, each asked to win by 10 cm (when this test
  // was written: 0.73, 0.91 and 1.24 m centre to centre; the paper's 5 runs
  // gave 0.58, 0.92 and 1.25 m).
  // - smb sees the human only as a lidar obstacle and drives on at full speed
  //   until it is in the way.
  // - cohan predicts the human's walk once it sees it and keeps its safety
  //   distance and time to collision: it slows and gives way.
  // - cohan-invisible anticipates the doorway: the invisible human Algorithm 1
  //   puts behind the left jamb, with the lower wall opposite at about its
  //   distance, is a wall passage once it is within 2 m (robot near x = 7.05,
  //   with or without a real human there), and Pass Through caps the speed at
  //   0.3 m/s. The human, in view from x = 6.85, steps into the corridor
  //   while cohan-invisible is at 0.36 m/s and cohan at 0.70 m/s.
  //   (Equation (6) itself adds about 1 cm here: the invisible human stays
  //   about 1.8 m from the footprint, where V / d = 0.83 is just over the 0.8
  //   threshold.)
  const Summary smb = run("corridor", "smb");
  EmergenceWatch cohan_watch;
  const Summary cohan = run("corridor", "cohan", &cohan_watch);
  EmergenceWatch invisible_watch;
  const Summary invisible = run("corridor", "cohan-invisible", &invisible_watch);
  ::testing::Test::RecordProperty("smb_min_human_distance_m", std::to_string(smb.min_human_distance_m));
  ::testing::Test::RecordProperty("cohan_min_human_distance_m", std::to_string(cohan.min_human_distance_m));
  ::testing::Test::RecordProperty("cohan_invisible_min_human_distance_m",
                                  std::to_string(invisible.min_human_distance_m));
  std::printf("corridor min human distance: smb %.3f, cohan %.3f, cohan-invisible %.3f m\n",
              smb.min_human_distance_m, cohan.min_human_distance_m, invisible.min_human_distance_m);
  EXPECT_GT(cohan.min_human_distance_m, smb.min_human_distance_m + 0.1);
  EXPECT_GT(invisible.min_human_distance_m, cohan.min_human_distance_m + 0.1);
  // Why: cohan-invisible reads the doorway as a wall passage before it is
  // there and goes into Pass Through; cohan never does. When the human steps
  // into the corridor, cohan-invisible is the slower one.
  std::printf("Pass Through from x %.2f; speed as the human steps out: cohan %.2f, cohan-invisible %.2f m/s\n",
              invisible_watch.pass_through_x, cohan_watch.speed_at_emergence, invisible_watch.speed_at_emergence);
  EXPECT_TRUE(std::isnan(cohan_watch.pass_through_x));
  EXPECT_LT(invisible_watch.pass_through_x, 8.0);
  ASSERT_FALSE(std::isnan(cohan_watch.speed_at_emergence));
  ASSERT_FALSE(std::isnan(invisible_watch.speed_at_emergence));
  EXPECT_LT(invisible_watch.speed_at_emergence, cohan_watch.speed_at_emergence - 0.1);
  for (const Summary* s : {&smb, &cohan, &invisible}) {
    EXPECT_TRUE(s->reached_goal) << s->planner;
    EXPECT_EQ(s->contacts.robot_human, 0) << s->planner;
  }
}

TEST(TebScenariosTest, TheCorridorOrderingHoldsOverFiveNoisyRuns) {
  // As the paper did, 5 runs each; here with 5 cm of Gaussian noise on each
  // tracked human coordinate, seeds 1 to 5, so each run differs (cohan gave
  // 0.88 to 0.95 m when this test was written, cohan-invisible 1.23 to 1.27,
  // smb 0.73). Means compared, each asked to win by 10 cm; every run reaches
  // the goal with no collision.
  Scenario scenario = loadScenario(library("corridor"));
  scenario.robot.perception.tracker.position_noise_stddev = 0.05;
  const char* profiles[] = {"smb", "cohan", "cohan-invisible"};
  double mean[3] = {0.0, 0.0, 0.0};
  for (int p = 0; p < 3; ++p) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      EpisodeOptions options;
      options.planner = profiles[p];
      options.seed = seed;
      options.canonical = true;  // only the tracker noise varies
      const Summary s = Episode(scenario, options).run();
      EXPECT_TRUE(s.reached_goal) << profiles[p] << " seed " << seed;
      EXPECT_EQ(s.contacts.robot_human, 0) << profiles[p] << " seed " << seed;
      mean[p] += s.min_human_distance_m / 5.0;
    }
  }
  std::printf("corridor, 5 noisy runs, mean min human distance: smb %.3f, cohan %.3f, cohan-invisible %.3f m\n",
              mean[0], mean[1], mean[2]);
  EXPECT_GT(mean[1], mean[0] + 0.1);
  EXPECT_GT(mean[2], mean[1] + 0.1);
}

TEST(TebScenariosTest, TheStoppingFormulationKeepsTheHumanFartherWithoutPassThrough) {
  // The corridor with passage detection off, so the invisible-human cost
  // alone must do it. The
  // paper's equation (6) at its 0.8 threshold barely acts here (the invisible
  // human stays about 1.8 m from the footprint; 0.95 m against cohan's 0.91
  // when this test was written). The "stopping" form acts within 2.5 m at
  // full speed: the robot keeps to the far side of the corridor and slows
  // before the door (1.54 m, in 24 s against cohan's 26 s). Asked: 0.3 m more
  // than cohan, never Pass Through, slower than cohan as the human steps out.
  // Both with straight predictions of people, as when it was written: she is
  // seen in the door before she steps out, and a prediction that turns her
  // along the corridor's far wall lets both robots brake less (stopping 0.65
  // m/s as she steps out against 0.47 with straight ones), which is the
  // tracker's doing, not the formulation's.
  Scenario stopping_scene = stoppingWithoutPassages("corridor");
  stopping_scene.robot.perception.tracker.predict_along_walls = false;
  Scenario cohan_scene = loadScenario(library("corridor"));
  cohan_scene.robot.perception.tracker.predict_along_walls = false;
  EmergenceWatch stopping_watch;
  const Summary stopping = run(stopping_scene, "cohan-invisible", &stopping_watch);
  EmergenceWatch cohan_watch;
  const Summary cohan = run(cohan_scene, "cohan", &cohan_watch);
  std::printf("no passages: cohan-invisible (stopping) %.3f m in %.1f s, cohan %.3f m in %.1f s\n",
              stopping.min_human_distance_m, stopping.time_to_goal_s, cohan.min_human_distance_m,
              cohan.time_to_goal_s);
  EXPECT_TRUE(stopping.reached_goal);
  EXPECT_EQ(stopping.contacts.robot_human, 0);
  EXPECT_TRUE(std::isnan(stopping_watch.pass_through_x));
  EXPECT_GT(stopping.min_human_distance_m, cohan.min_human_distance_m + 0.3);
  EXPECT_LT(stopping_watch.speed_at_emergence, cohan_watch.speed_at_emergence - 0.1);
  EXPECT_LT(stopping.time_to_goal_s, 1.6 * cohan.time_to_goal_s);  // cautious, not crawling
}

TEST(TebScenariosTest, TheStoppingFormulationNeedsNoPassThroughToGoThroughDoors) {
  // The office, room to room through two 1.2 m doors, with passage detection
  // off: the paper's form then freezes at a door (the problem of its
  // section III-A; 90 s time limit when this test was written), which is
  // what Pass Through is for. The stopping form goes through (72.8 s): at a
  // door the robot may stand still for free but cannot lower the cost by
  // waiting, so the time and path terms carry it on, slowly.
  DoorWatch watch;
  const Summary s = run(stoppingWithoutPassages("office"), "cohan-invisible", &watch);
  EXPECT_TRUE(s.reached_goal) << endReasonName(s.end_reason);
  EXPECT_EQ(s.contacts.robot_human, 0);
  EXPECT_EQ(s.contacts.robot_wall, 0);
  EXPECT_FALSE(watch.pass_through);
}


TEST(TebScenariosTest, ASwerveRoundAPersonDoesNotEndOnAWall) {
  // Runs where the band planner, turning away from a person, touched a wall
  // with planner.teb.fallback.admissible_speed off (found by sweeping
  // room_exit, doorway and side_doors with cohan and smb over seeds
  // 1001-1010 and the admissible speed off and on, the scene's variation
  // drawn): smb in the head-on doorway, seed 1007; cohan in the side-door
  // corridor, seeds 1001 and 1004. With it on none touches: the command is
  // slowed until braking from it stays 0.05 m clear. Such contacts hang on
  // the exact trajectory, so "off" is only required to touch in most of
  // them: a planner change that moves one still leaves the test meaningful.
  const struct {
    const char* scenario;
    const char* profile;
    std::uint64_t seed;
  } cases[] = {{"doorway", "smb", 1007}, {"side_doors", "cohan", 1001}, {"side_doors", "cohan", 1004}};
  int touching_without = 0;
  for (const auto& c : cases) {
    for (const bool admissible : {false, true}) {
      Scenario scenario = loadScenario(library(c.scenario));
      scenario.planner.params.teb.fallback.admissible_speed = admissible;
      // The cases were found with straight predictions of people (the
      // trajectories they hang on change with predictions along walls).
      scenario.robot.perception.tracker.predict_along_walls = false;
      EpisodeOptions options;
      options.planner = c.profile;
      options.seed = c.seed;
      const Summary s = Episode(scenario, options).run();
      EXPECT_TRUE(s.reached_goal) << c.scenario << " " << c.profile << " " << c.seed << " admissible " << admissible;
      if (admissible) {
        EXPECT_EQ(s.contacts.robot_wall, 0) << c.scenario << " " << c.profile << " " << c.seed;
      } else if (s.contacts.robot_wall > 0) {
        ++touching_without;
      }
    }
  }
  EXPECT_GE(touching_without, 2);
}

}  // namespace
}  // namespace lookout::scenarios
