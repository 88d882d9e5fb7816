// Recorded people in scenario files: the track file resolved next to the
// scenario and read, its errors at the CSV's line, the rules between a
// track and the other keys, the library's recorded crossing run to the goal,
// the switch to the social force deciding a meeting, and the same seed
// giving the same log.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario_file_fixture.hpp"
#include "lookout/agents/track_player.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/scenarios/scenario_warnings.hpp"
#include "lookout/scenarios/variation.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

// validScenario()'s room with its person replaced by a recorded one.
std::string roomWith(const std::string& human) {
  const std::string room = testing::validScenario();
  return room.substr(0, room.find("  - name: a")) + human;
}

constexpr const char* kTrack = "time,x,y\n0,2.0,0.6\n2,2.0,2.4\n";

sim::InputError errorOf(const std::string& path) {
  try {
    const Scenario s = loadScenario(path);
    validatePlacement(s, sim::DistanceField(buildStaticMap(s).grid));
  } catch (const sim::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted " << path;
  return sim::InputError("", -1, "", "");
}

TEST(TrackScenario, TheFileIsFoundNextToTheScenario) {
  TempDir dir;
  fs::create_directories(dir.path() / "scenes");
  fs::create_directories(dir.path() / "tracks");
  dir.write("tracks/a.csv", kTrack);
  const std::string path =
      dir.write("scenes/room.yaml", roomWith("  - name: a\n    track: {file: ../tracks/a.csv, time_offset: 0.5}\n"));
  const Scenario s = loadScenario(path);
  ASSERT_EQ(s.humans.size(), 1u);
  const agents::TrackConfig& t = s.humans[0].track;
  EXPECT_TRUE(fs::equivalent(t.file, dir.path() / "tracks" / "a.csv"));
  ASSERT_EQ(t.points.size(), 2u);
  EXPECT_EQ(t.points[1].line, 3);
  EXPECT_EQ(t.time_offset, 0.5);
  // It starts where the track is at 0.5 s: a quarter of the way, y = 0.6 + 1.8 / 4.
  EXPECT_DOUBLE_EQ(s.humans[0].start.x(), 2.0);
  EXPECT_NEAR(s.humans[0].start.y(), 1.05, 1e-12);
}

TEST(TrackScenario, AMissingFileIsNamedAtTheScenariosLine) {
  TempDir dir;
  const std::string path = dir.write("room.yaml", roomWith("  - name: a\n    track:\n      file: absent.csv\n"));
  const sim::InputError e = errorOf(path);
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.line(), 15);
  EXPECT_EQ(e.key(), "humans[0].track.file");
  EXPECT_NE(e.rule().find("no such track file"), std::string::npos);
}

TEST(TrackScenario, ARowErrorIsNamedAtTheTrackFilesLine) {
  TempDir dir;
  const std::string csv = dir.write("a.csv", "time,x,y\n0,2,0.6\n1,2,nan\n");
  const sim::InputError e = errorOf(dir.write("room.yaml", roomWith("  - name: a\n    track: {file: a.csv}\n")));
  EXPECT_EQ(e.file(), csv);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "y");
}

TEST(TrackScenario, ATrackExcludesARouteAnotherStartAndTheHumansLoop) {
  TempDir dir;
  dir.write("a.csv", kTrack);
  struct Case {
    const char* extra;
    const char* key;
  };
  for (const Case c : {Case{"    route: [[2, 2]]\n", "humans[0].route"}, Case{"    start: [1, 1]\n", "humans[0].start"},
                       Case{"    loop: true\n", "humans[0].loop"}}) {
    const sim::InputError e =
        errorOf(dir.write("room.yaml", roomWith(std::string("  - name: a\n    track: {file: a.csv}\n") + c.extra)));
    EXPECT_EQ(e.key(), c.key) << c.extra;
    EXPECT_EQ(e.line(), 15) << c.extra;
  }
  // The start on the track itself the file may repeat (config --print does).
  const std::string repeated = roomWith("  - name: a\n    start: [2.0, 0.6]\n    track: {file: a.csv}\n");
  EXPECT_NO_THROW(loadScenario(dir.write("ok.yaml", repeated)));
}

TEST(TrackScenario, ALoopMustCloseAndTheStartBeClearOfWalls) {
  TempDir dir;
  dir.write("a.csv", kTrack);
  const sim::InputError open =
      errorOf(dir.write("loop.yaml", roomWith("  - name: a\n    track: {file: a.csv, loop: true}\n")));
  EXPECT_EQ(open.key(), "humans[0].track.loop");
  EXPECT_NE(open.rule().find("within 0.1 m"), std::string::npos) << open.rule();
  dir.write("wall.csv", "time,x,y\n0,2.0,0.1\n2,2.0,2.4\n");
  const sim::InputError wall = errorOf(dir.write("wall.yaml", roomWith("  - name: a\n    track: {file: wall.csv}\n")));
  EXPECT_EQ(wall.key(), "humans[0].track");
  EXPECT_EQ(wall.line(), 14);
  EXPECT_NE(wall.rule().find("start on its track"), std::string::npos) << wall.rule();
}

TEST(TrackScenario, ALaterRowInAWallOrTooFastIsAWarning) {
  TempDir dir;
  const std::string csv = dir.write("a.csv", "time,x,y\n0,2.0,0.6\n1,2.0,1.5\n1.1,2.0,2.95\n");
  const Scenario s = loadScenario(dir.write("room.yaml", roomWith("  - name: a\n    track: {file: a.csv}\n")));
  const sim::DistanceField field(buildStaticMap(s).grid);
  const std::vector<ScenarioWarning> warnings = scenarioWarnings(s, field);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0].file, csv);
  EXPECT_EQ(warnings[0].line, 4);
  EXPECT_NE(warnings[0].text.find("closer to a wall"), std::string::npos) << warnings[0].text;
  EXPECT_EQ(warnings[1].line, 4);  // 1.45 m in 0.1 s
  EXPECT_NE(warnings[1].text.find("14.5"), std::string::npos) << warnings[1].text;
}

const std::string kCrossing = std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/recorded_crossing.yaml";

TEST(TrackScenario, TheRecordedCrossingReachesTheGoalWithoutContact) {
  for (const char* profile : {"cohan", "cohan-invisible"}) {
    SCOPED_TRACE(profile);
    EpisodeOptions options;
    options.canonical = true;
    options.planner = profile;
    const Summary summary = Episode(loadScenario(kCrossing), options).run();
    EXPECT_TRUE(summary.reached_goal);
    EXPECT_EQ(summary.contacts.robot_human, 0);
    EXPECT_EQ(summary.contacts.robot_wall, 0);
  }
}

TEST(TrackScenario, VariationShiftsARecordedPersonInTimeNotInSpace) {
  // recorded_crossing's trigger_time 0.5: each person's time_offset moves by
  // at most 0.5 s, and its start is where the track then is.
  const Scenario written = loadScenario(kCrossing);
  const sim::DistanceField field(buildStaticMap(written).grid);
  bool shifted = false;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Scenario varied = written;
    sim::Rng rng(seed);
    applyVariation(varied, field, rng);
    for (size_t i = 0; i < varied.humans.size(); ++i) {
      const agents::HumanConfig& h = varied.humans[i];
      EXPECT_LE(std::abs(h.track.time_offset), 0.5);
      shifted = shifted || h.track.time_offset != 0.0;
      EXPECT_EQ(h.start, agents::trackStart(h.track));
      EXPECT_EQ(h.track.points.size(), written.humans[i].track.points.size());
    }
  }
  EXPECT_TRUE(shifted);
}

std::string logOf(const Scenario& scenario, const EpisodeOptions& options) {
  TempDir dir;
  const std::string path = (dir.path() / "log.csv").string();
  Episode episode(scenario, options);
  CsvLog log(path);
  episode.addObserver(&log);
  episode.run();
  return testing::readFile(path);
}

TEST(TrackScenario, TheSameSeedGivesTheSameLog) {
  EpisodeOptions options;
  options.seed = 7;  // with the file's variation
  const Scenario scenario = loadScenario(kCrossing);
  const std::string first = logOf(scenario, options);
  ASSERT_GT(first.size(), 1000u);
  EXPECT_EQ(logOf(scenario, options), first);
  options.seed = 8;
  EXPECT_NE(logOf(scenario, options), first);
}

// A recorded person walking head-on down a 3 m corridor at the robot, the
// simple planner's robot stopping for it: the recording alone walks into the
// robot; with the switch at 2.5 m the person walks round it.
Summary headOn(double within) {
  TempDir dir;
  dir.write("head_on.csv", "time,x,y\n0,9.0,1.5\n8,1.0,1.5\n");
  const std::string path = dir.write("head_on.yaml", R"(name: head_on
map:
  walls:
    - segment: {from: [0, 0], to: [10, 0], thickness: 0.2}
    - segment: {from: [0, 3], to: [10, 3], thickness: 0.2}
robot:
  start: [1.0, 1.5, 0]
  goal: [9.0, 1.5]
humans:
  - name: oncoming
    speed: 1.0
    track: {file: head_on.csv, switch_to_social_force: {within: )" + std::to_string(within) + R"(}}
planner: {profile: simple}
simulation: {time_limit: 40}
)");
  EpisodeOptions options;
  options.canonical = true;
  return Episode(loadScenario(path), options).run();
}

TEST(TrackScenario, TheSwitchToTheSocialForceDecidesTheMeeting) {
  const Summary replay = headOn(0.0);
  EXPECT_GT(replay.contacts.robot_human, 0);
  const Summary switched = headOn(2.5);
  EXPECT_EQ(switched.contacts.robot_human, 0);
  EXPECT_GT(switched.min_human_distance_m, 0.3 + 0.34);
}

}  // namespace
}  // namespace lookout::scenarios
