// The band planner's profiles on the built-in scenarios, whole episodes:
// every profile reaches the goal of each built-in scenario with no
// collision; in the door scenario cohan-invisible goes through the doorway
// (the invisible-human constraint must not freeze it, the problem of the
// paper's section III-A: Pass Through switches the cost off and caps the
// speed); in the corridor, cohan keeps the human who steps out farther than
// smb does (the paper's Table III ordering, but for cohan-invisible: see the
// last test).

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
  // corridor.yaml: the human steps out of the side opening and crosses ahead
  // of the robot. smb sees it only as an obstacle and drives on at full speed
  // (0.77 m, centre to centre, when this test was written); cohan keeps its
  // safety distance and time to collision once it sees the human (0.93 m):
  // asked to beat smb by 5 cm.
  //
  // Not asserted: cohan-invisible beating cohan. With the reference code's
  // equation (6) parameters (V 1.5, a 0.68, threshold 0.8, weight 2) the term
  // is active only for d < V / 0.8 = 1.875 m within the 0.5 s reaction time,
  // nearer than Algorithm 1 puts the side opening's human while its corner is
  // in the front half, so cohan-invisible drives as cohan (0.93 m). Threshold
  // 0.4 with weight 20 gave 1.15 m here but froze the robot at a plain corner
  // (TebAvoidanceTest's corner run): see the note on issue 4.
  const Summary smb = run("corridor", "smb");
  const Summary cohan = run("corridor", "cohan");
  const Summary invisible = run("corridor", "cohan-invisible");
  ::testing::Test::RecordProperty("smb_min_human_distance_m", std::to_string(smb.min_human_distance_m));
  ::testing::Test::RecordProperty("cohan_min_human_distance_m", std::to_string(cohan.min_human_distance_m));
  ::testing::Test::RecordProperty("cohan_invisible_min_human_distance_m",
                                  std::to_string(invisible.min_human_distance_m));
  std::printf("corridor min human distance: smb %.3f, cohan %.3f, cohan-invisible %.3f m\n",
              smb.min_human_distance_m, cohan.min_human_distance_m, invisible.min_human_distance_m);
  EXPECT_GT(cohan.min_human_distance_m, smb.min_human_distance_m + 0.05);
  for (const Summary* s : {&smb, &cohan, &invisible}) {
    EXPECT_TRUE(s->reached_goal) << s->planner;
    EXPECT_EQ(s->contacts.robot_human, 0) << s->planner;
  }
}

}  // namespace
}  // namespace lookout::scenarios
