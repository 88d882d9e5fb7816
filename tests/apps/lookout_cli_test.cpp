// The `lookout` command line as a user meets it: exit codes, files written,
// messages that name the file and line.

#include <gtest/gtest.h>


#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "fixtures/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using lookout::testing::lookout;
using lookout::testing::Result;

using TempFolder = lookout::testing::TempDir;

TEST(LookoutCli, HelpListsTheCommands) {
  const Result r = lookout("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* command : {"run", "validate", "detect", "sweep"}) {
    EXPECT_NE(r.output.find(command), std::string::npos) << command;
  }
}

TEST(LookoutCli, RunWritesSummaryAndLogWithEveryField) {
  TempFolder out;
  const Result r = lookout("run scenarios/library/door.yaml --quiet --out " + out.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, "");  // --quiet prints nothing
  std::ifstream summary_file(out.path() / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(summary_file);
  for (const char* key :
       {"reached_goal", "time_to_goal_s", "path_length_m", "min_human_distance_m", "min_human_clearance_m",
        "humans", "collisions_human", "collisions_static", "mean_speed", "max_speed",
        "time_fraction_clearance_under_0_45m", "time_fraction_clearance_under_1_2m", "steps", "sim_time_s",
        "wall_time_s", "planner_failures", "planner_ms_median", "planner_ms_p99"}) {
    EXPECT_TRUE(summary.contains(key)) << key;
  }
  EXPECT_TRUE(summary["reached_goal"].get<bool>());
  EXPECT_EQ(summary["humans"][0]["name"], "crossing");

  std::ifstream log(out.path() / "log.csv");
  std::string header;
  std::getline(log, header);
  EXPECT_EQ(header.rfind("time,x,y,yaw,v,w,", 0), 0u) << header;
  EXPECT_NE(header.find("h0_x,h0_y,h0_vx,h0_vy,h0_active"), std::string::npos) << header;
  int rows = 0;
  for (std::string line; std::getline(log, line);) ++rows;
  EXPECT_EQ(rows, summary["steps"].get<int>());
  EXPECT_FALSE(fs::exists(out.path() / "log.csv.part"));
}

TEST(LookoutCli, RunPrintsOneLineSummary) {
  TempFolder out;
  const Result r = lookout("run scenarios/library/door.yaml --out " + out.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("door [simple, seed 1]: reached the goal"), std::string::npos) << r.output;
}

TEST(LookoutCli, MalformedScenarioExitsTwoWithFileAndLine) {
  TempFolder dir;
  const fs::path bad = dir.path() / "bad.yaml";
  std::ofstream(bad) << "map:\n  resolution: 0.05\n  walls:\n    - box: {center: [0, 0], size: [1, 1]}\n"
                        "robot:\n  start: [3, 3, 0]\n  goal: [4, 4]\n  speed: 2\n";
  for (const std::string& command : {"validate " + bad.string(),
                                     "run " + bad.string() + " --out " + (dir.path() / "out").string()}) {
    const Result r = lookout(command);
    EXPECT_EQ(r.code, 2) << r.output;
    // "speed" is on line 8 under robot:
    EXPECT_NE(r.output.find(bad.string() + ":8: robot.speed: unknown key"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "summary.json"));
}

TEST(LookoutCli, VideoNotNamedMp4IsBadInputAndLeavesNoFolder) {
  // The encoder writes MP4 whatever the name: an .avi name is refused before
  // anything is written, and the --out folder (two new levels) is not made.
  TempFolder dir;
  const Result r = lookout("run scenarios/library/door.yaml --out " + (dir.path() / "new" / "out").string() +
                           " --video " + (dir.path() / "door.avi").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("door.avi: --video: must name an .mp4 file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "new"));
  EXPECT_FALSE(fs::exists(dir.path() / "door.avi"));
}

TEST(LookoutCli, FailedRunRemovesTheFoldersItMade) {
  // /proc refuses new folders, so the frame writer fails once the episode is
  // set up and --out has been created: the failed run takes --out away
  // again. A folder that was there before stays, with its files.
  TempFolder dir;
  const fs::path fresh = dir.path() / "fresh";
  Result r = lookout("run scenarios/library/door.yaml --out " + fresh.string() + " --frames /proc/lookout/frames");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--frames"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(fresh));

  const fs::path existing = dir.path() / "existing";
  fs::create_directories(existing);
  std::ofstream(existing / "notes.txt") << "mine\n";
  r = lookout("run scenarios/library/door.yaml --out " + existing.string() + " --frames /proc/lookout/frames");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(fs::exists(existing / "notes.txt"));
  EXPECT_FALSE(fs::exists(existing / "log.csv"));
  EXPECT_FALSE(fs::exists(existing / "summary.json"));
}

TEST(LookoutCli, ValidateAcceptsTheBuiltInScenarios) {
  for (const char* name : {"door", "corridor", "office"}) {
    const Result r = lookout(std::string("validate scenarios/library/") + name + ".yaml");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find(": ok"), std::string::npos) << r.output;
  }
}

TEST(LookoutCli, UnknownPlannerIsBadInput) {
  TempFolder out;
  const Result r = lookout("run scenarios/library/door.yaml --planner teleport --out " + out.path().string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("simple"), std::string::npos) << r.output;  // lists the known profiles
}

TEST(LookoutCli, UnknownOptionIsBadInput) {
  const Result r = lookout("run scenarios/library/door.yaml --sed 3");
  EXPECT_EQ(r.code, 2) << r.output;
}

}  // namespace

namespace {

std::string sharedMap(const std::string& name) { return std::string(LOOKOUT_SHARED_DIR) + "/maps/" + name + ".yaml"; }

TEST(LookoutDetect, JsonLineHasTheContractFields) {
  if (!fs::exists(sharedMap("simple_rooms"))) GTEST_SKIP() << "no shared maps";
  const Result r = lookout("detect " + sharedMap("simple_rooms") + " --pose 3,3,0 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["pose"], nlohmann::json::array({3.0, 3.0, 0.0}));
  ASSERT_TRUE(j["corners"].is_array());
  for (const auto& corner : j["corners"]) EXPECT_EQ(corner.size(), 4u);
  ASSERT_TRUE(j["invisible_humans"].is_array());
  for (const auto& human : j["invisible_humans"]) {
    EXPECT_TRUE(human.contains("x") && human.contains("y") && human.contains("yaw"));
  }
  const std::string type = j["passage"]["type"];
  EXPECT_TRUE(type == "none" || type == "door" || type == "pillar" || type == "wall") << type;
  EXPECT_FALSE(j.contains("scan"));
}

TEST(LookoutDetect, ScanFlagAddsTheMapScanRanges) {
  if (!fs::exists(sharedMap("simple_rooms"))) GTEST_SKIP() << "no shared maps";
  const Result r = lookout("detect " + sharedMap("simple_rooms") + " --pose 3,3,0 --json --scan");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  // The paper's custom laser: 1081 rays over 270 degrees (0.25 degree apart), 7 m.
  ASSERT_TRUE(j.contains("scan"));
  EXPECT_EQ(j["scan"]["ranges"].size(), 1081u);
  EXPECT_NEAR(j["scan"]["angle_increment"].get<double>(), 0.25 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["scan"]["range_max"].get<double>(), 7.0);
}

TEST(LookoutDetect, BadPosesAreReportedAndTheRestGoOn) {
  if (!fs::exists(sharedMap("simple_rooms"))) GTEST_SKIP() << "no shared maps";
  TempFolder dir;
  const fs::path poses = dir.path() / "poses.csv";
  // a free pose, one off the map, one inside the border wall, a free one again
  std::ofstream(poses) << "3,3,0\n-5,-5,0\n0.02,0.02,0\n3,3,1.57\n";
  const Result r = lookout("detect " + sharedMap("simple_rooms") + " --poses " + poses.string() + " --json");
  EXPECT_EQ(r.code, 2) << r.output;
  std::istringstream lines(r.output);
  std::vector<nlohmann::json> objects;
  for (std::string line; std::getline(lines, line);) objects.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(objects.size(), 4u) << r.output;
  EXPECT_FALSE(objects[0].contains("error"));
  EXPECT_TRUE(objects[1].contains("error"));
  EXPECT_TRUE(objects[2].contains("error"));
  EXPECT_FALSE(objects[3].contains("error"));
}

TEST(LookoutDetect, MalformedCsvLineNamesFileAndLine) {
  if (!fs::exists(sharedMap("simple_rooms"))) GTEST_SKIP() << "no shared maps";
  TempFolder dir;
  const fs::path poses = dir.path() / "poses.csv";
  std::ofstream(poses) << "3,3,0\n3,abc,0\n";
  const Result r = lookout("detect " + sharedMap("simple_rooms") + " --poses " + poses.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(poses.string() + ":2:"), std::string::npos) << r.output;
}

}  // namespace
