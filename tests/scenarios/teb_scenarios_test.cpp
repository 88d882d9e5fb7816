// The band planner's profiles on the built-in scenarios, whole episodes:
// every profile reaches the goal of door.yaml and corridor.yaml with no
// collision; in the door scenario cohan-invisible goes through the doorway
// (the invisible-human constraint must not freeze it, the problem of the
// paper's section III-A: Pass Through switches the cost off and caps the
// speed). The corridor's minimum distances are recorded as test properties
// (see the note in the last test).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "scenarios/episode.hpp"
#include "scenarios/scenario_loader.hpp"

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
    if (r.mode == "pass_through") pass_through = true;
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

Summary run(const std::string& scenario, const std::string& profile, EpisodeObserver* observer = nullptr) {
  EpisodeOptions options;
  options.planner = profile;
  Episode episode(loadScenario(library(scenario)), options);
  if (observer != nullptr) episode.addObserver(observer);
  return episode.run();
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
    ::testing::Combine(::testing::Values("door", "corridor"), ::testing::Values("smb", "cohan", "cohan-invisible")),
    [](const auto& info) {
      std::string name = std::get<0>(info.param) + "_" + std::get<1>(info.param);
      for (char& c : name) {
        if (c == '-') c = '_';
      }
      return name;
    });

TEST(TebScenariosTest, InTheCorridorTheSideOpeningIsAWallPassage) {
  // Why cohan-invisible cannot keep more distance than cohan in
  // corridor.yaml as written (reported, not asserted): the side opening
  // with the opposite wall makes the paper's wall passage (the mirrored
  // ray's range within 1 m of the invisible human's distance), so the robot
  // is in Pass Through, the invisible-human cost off, from the first
  // detection on; and the corridor's centre line is 1.46 m (surface) from
  // the invisible human, beyond equation (6)'s reach (V / 0.8 = 1.875 m, and
  // only within the 0.5 s reaction time; at dt = 1 s, 1.03 m).
  DoorWatch watch;
  const Summary s = run("corridor", "cohan-invisible", &watch);
  EXPECT_TRUE(s.reached_goal);
  EXPECT_TRUE(watch.pass_through);
}

}  // namespace
}  // namespace lookout::scenarios
