// When the episode replans its global path: at every planner.replan_period by
// default, and with planner.global.replan_stray_distance > 0 only when the
// robot strayed from the path or the safety period ran out. A replan shows in
// the log as a path ahead that is not the tail of the previous step's (the
// new path starts at the robot, between the old path's points).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"

namespace lookout::scenarios {
namespace {

// Counts the steps whose path ahead is not a tail of the previous step's.
class ReplanCounter : public EpisodeObserver {
 public:
  void step(const StepRecord& record) override {
    const std::vector<sim::Vec2>& now = record.global_path;
    if (!previous_.empty() && !isTail(now, previous_)) ++replans_;
    previous_ = now;
  }
  int replans() const { return replans_; }

 private:
  static bool isTail(const std::vector<sim::Vec2>& tail, const std::vector<sim::Vec2>& of) {
    if (tail.size() > of.size()) return false;
    return std::equal(tail.begin(), tail.end(), of.end() - static_cast<long>(tail.size()));
  }
  std::vector<sim::Vec2> previous_;
  int replans_ = 0;
};

struct DoorRun {
  Summary summary;
  int replans = 0;
};

DoorRun runDoor(double stray_distance, double safety_period) {
  Scenario scenario = loadScenario(std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/door.yaml");
  scenario.planner.params.global.replan_stray_distance = stray_distance;
  scenario.planner.params.global.replan_safety_period = safety_period;
  EpisodeOptions options;
  options.canonical = true;
  Episode episode(scenario, options);
  ReplanCounter counter;
  episode.addObserver(&counter);
  DoorRun run;
  run.summary = episode.run();
  run.replans = counter.replans();
  return run;
}

TEST(ReplanRule, ByDefaultThePathIsReplannedEveryPeriod) {
  // The door run with `simple` takes about 15 s; replan_period 1 s: a plan at
  // t = 0 and one every second after, so at least 12 replans (the robot
  // needs more than 12.4 s for 8.7 m at 0.7 m/s) and at most one per second.
  const DoorRun run = runDoor(0.0, 10.0);
  ASSERT_TRUE(run.summary.reached_goal);
  EXPECT_GE(run.replans, 12);
  EXPECT_LE(run.replans, static_cast<int>(run.summary.sim_time_s) + 1);
}

TEST(ReplanRule, OnThePathOnlyTheSafetyPeriodReplans) {
  // Stray distance 1 m: the pure-pursuit follower (lookahead 0.8 m) stays
  // well within it, so the only replans are the safety period's: at t = 6 and
  // t = 12 s with a period of 6 s in a run of 12.4 to 18 s.
  const DoorRun run = runDoor(1.0, 6.0);
  ASSERT_TRUE(run.summary.reached_goal);
  EXPECT_EQ(run.replans, run.summary.sim_time_s > 18.0 ? 3 : 2);
}

TEST(ReplanRule, StrayingFromThePathReplans) {
  // A stray distance of 1 mm is below the path points' own spacing (up to
  // 5 cm from the robot to the nearest point of a path resampled at 0.1 m):
  // the robot counts as off the path at nearly every period, so nearly every
  // period replans, as with the default rule.
  const DoorRun strict = runDoor(0.001, 1000.0);
  const DoorRun loose = runDoor(1000.0, 1000.0);
  ASSERT_TRUE(strict.summary.reached_goal);
  ASSERT_TRUE(loose.summary.reached_goal);
  EXPECT_GE(strict.replans, 10);
  EXPECT_EQ(loose.replans, 0);  // one plan at t = 0, never again
}

}  // namespace
}  // namespace lookout::scenarios
