// An episode stepped from outside (start, step, finish), as the Python
// environment steps it: with the profile's planner it is run() itself; with
// the caller's commands the base carries them out, within its limits.

#include <gtest/gtest.h>

#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::scenarios {
namespace {

using testing::TempDir;
using testing::readFile;

Scenario door() { return loadScenario(std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/door.yaml"); }

TEST(EpisodeStepping, StepsWithItsPlannerLogWhatRunLogs) {
  EpisodeOptions options;
  options.planner = "cohan";
  options.seed = 3;
  TempDir dir;
  const std::string whole = (dir.path() / "run.csv").string();
  const std::string stepped = (dir.path() / "stepped.csv").string();
  {
    Episode episode(door(), options);
    CsvLog log(whole);
    episode.addObserver(&log);
    episode.run();
  }
  Summary summary;
  {
    Episode episode(door(), options);
    CsvLog log(stepped);
    episode.addObserver(&log);
    episode.start();
    while (!episode.ended()) episode.step();
    summary = episode.finish();
  }
  EXPECT_EQ(summary.end_reason, EndReason::Goal);
  EXPECT_EQ(readFile(stepped), readFile(whole));
}

TEST(EpisodeStepping, TheCallersCommandIsRampedByTheBase) {
  // From rest, (0.5, 0) for one control period of 10 physics steps of
  // 0.01 s: the base ramps at 0.3 m/s^2, v_k = 0.003 k, so the robot moves
  // 0.01 * 0.003 * (1 + ... + 10) = 0.00165 m and reaches 0.03 m/s.
  EpisodeOptions options;
  options.canonical = true;
  Episode episode(door(), options);
  episode.start();
  EXPECT_DOUBLE_EQ(episode.plannerInput().robot.pose.x, 1.5);
  episode.step(sim::Twist{0.5, 0.0});
  EXPECT_NEAR(episode.sensedStep().time, 0.1, 1e-12);
  EXPECT_NEAR(episode.plannerInput().robot.pose.x, 1.5 + 0.00165, 1e-6);
  EXPECT_NEAR(episode.plannerInput().robot.twist.v, 0.03, 1e-6);
  EXPECT_EQ(episode.sensedStep().index, 1);
  EXPECT_EQ(episode.plannerInput().perception, &episode.sensedStep().perception);
}

TEST(EpisodeStepping, TheStepAtTheTimeLimitEndsTheEpisodeOnceActedOn) {
  Scenario scenario = door();
  scenario.simulation.time_limit = 1.0;
  EpisodeOptions options;
  options.canonical = true;
  Episode episode(scenario, options);
  episode.start();
  int steps = 0;
  while (!episode.ending()) {
    episode.step(sim::Twist{});
    ++steps;
  }
  EXPECT_EQ(steps, 10);  // sensed at t = 1.0 after ten periods
  EXPECT_FALSE(episode.ended());
  EXPECT_THROW(episode.finish(), sim::ProgrammerError);
  episode.step(sim::Twist{});
  EXPECT_TRUE(episode.ended());
  EXPECT_THROW(episode.step(), sim::ProgrammerError);
  const Summary summary = episode.finish();
  EXPECT_EQ(summary.end_reason, EndReason::TimeLimit);
  EXPECT_EQ(summary.steps, 11);
}

}  // namespace
}  // namespace lookout::scenarios
