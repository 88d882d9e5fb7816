// The `lookout` command line as a user meets it: exit codes, files written,
// messages that name the file and line.

#include <gtest/gtest.h>


#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
        "time_fraction_clearance_under_0_45m", "time_fraction_clearance_under_1_2m", "min_first_seen_distance_m",
        "time_fraction_pass_through", "steps", "sim_time_s",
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

TEST(LookoutCli, VideoNotNamedMp4WebmOrGifIsBadInputAndLeavesNoFolder) {
  // The encoder writes MP4, WebM or GIF by the name: an .avi name is refused
  // before anything is written, and the --out folder (two new levels) is not made.
  TempFolder dir;
  const Result r = lookout("run scenarios/library/door.yaml --out " + (dir.path() / "new" / "out").string() +
                           " --video " + (dir.path() / "door.avi").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("door.avi: --video: must name an .mp4 (H.264), .webm (VP9) or .gif file"), std::string::npos) << r.output;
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

// The repository's two-rooms plan (tests/fixtures/maps, drawn by draw_maps.py):
// 8 x 5 m, free interior [0.1, 7.9] x [0.1, 4.9], a dividing wall x in
// [4.0, 4.1] with a 1 m door y in [2.0, 3.0].
std::string twoRooms() { return std::string(LOOKOUT_TEST_MAPS_DIR) + "/two_rooms.yaml"; }

// The robot at (3, 2.5) facing the door, 1 m from the wall, on the door's
// centre line: the plan is symmetric about y = 2.5, and so is the answer.
// Upper jamb: ray 638 (24.5 deg) meets its lower face y = 3 at
// x = 3 + 0.5 / tan 24.5 = 4.097150 (V1); ray 637 (24.25 deg) passes the door
// and meets the east wall at (7.9, 2.5 + 4.9 tan 24.25) = (7.9, 4.707289) (V2).
// u = (V2 - V1) / |V2 - V1| = (0.912280, 0.409568), n = (-0.409568, 0.912280),
// H(s) = V1 + s u + 0.45 n: at s = 0.4 H = (4.277756, 3.574353) is 0.178 from
// the jamb's east face x = 4.1 (< 0.3); at s = 0.6 H = (4.460212, 3.656267),
// 0.360 from it and hidden (bearing 38.37 deg, the ray there meets the jamb at
// x = 4, y = 3.292, 1.276 m < 1.863 m). The lower jamb gives the mirror image
// (4.460212, 1.343733). Sides 1.862571 each, base 2.312533 (in [1.6, 3]);
// the centre ray runs through the door to x = 7.9, 4.9 m, past the bisector
// 1.460: a door.
TEST(LookoutDetect, JsonLineHasTheContractFieldsAndFindsTheDoor) {
  const Result r = lookout("detect " + twoRooms() + " --pose 3,2.5,0 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["pose"], nlohmann::json::array({3.0, 2.5, 0.0}));
  ASSERT_TRUE(j["corners"].is_array());
  ASSERT_EQ(j["corners"].size(), 2u);
  for (const auto& corner : j["corners"]) {
    ASSERT_EQ(corner.size(), 4u);
    EXPECT_NEAR(corner[0].get<double>(), 4.097150, 1e-6);  // V1 on a jamb's door face
    EXPECT_NEAR(corner[2].get<double>(), 7.9, 1e-9);       // V2 on the east wall
  }
  ASSERT_TRUE(j["invisible_humans"].is_array());
  ASSERT_EQ(j["invisible_humans"].size(), 2u);
  for (const auto& human : j["invisible_humans"]) {
    ASSERT_TRUE(human.contains("x") && human.contains("y") && human.contains("yaw"));
    EXPECT_NEAR(human["x"].get<double>(), 4.460212, 1e-6);
    EXPECT_NEAR(std::abs(human["y"].get<double>() - 2.5), 1.156267, 1e-6);
  }
  EXPECT_NEAR(j["invisible_humans"][0]["y"].get<double>() + j["invisible_humans"][1]["y"].get<double>(), 5.0, 1e-9);
  EXPECT_EQ(j["passage"]["type"], "door");
  EXPECT_NEAR(j["passage"]["width"].get<double>(), 2.312533, 1e-6);
  EXPECT_EQ(j["passage"]["apex"], nlohmann::json::array({3.0, 2.5}));
  EXPECT_FALSE(j.contains("scan"));
}

TEST(LookoutDetect, ScanFlagAddsTheMapScanRanges) {
  const Result r = lookout("detect " + twoRooms() + " --pose 3,2.5,0 --json --scan");
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  // The paper's custom laser: 1081 rays over 270 degrees (0.25 degree apart), 7 m.
  ASSERT_TRUE(j.contains("scan"));
  const auto& ranges = j["scan"]["ranges"];
  ASSERT_EQ(ranges.size(), 1081u);
  EXPECT_NEAR(j["scan"]["angle_increment"].get<double>(), 0.25 * M_PI / 180.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["scan"]["range_max"].get<double>(), 7.0);
  // From (3, 2.5) facing +x, ray i at -135 + 0.25 i deg:
  //   540 (0 deg): through the door to the east wall x = 7.9, 4.9 m.
  //   900 (90 deg) and 180 (-90 deg): the walls y = 4.9 and y = 0.1, 2.4 m.
  //   0 (-135 deg): the south wall y = 0.1 at 2.4 / sin 45 = 3.394113 before
  //   the west wall x = 0.1 at 2.9 / cos 45 = 4.101219; 1080 (135 deg) the
  //   north wall, by symmetry.
  EXPECT_NEAR(ranges[540].get<double>(), 4.9, 1e-9);
  EXPECT_NEAR(ranges[900].get<double>(), 2.4, 1e-9);
  EXPECT_NEAR(ranges[180].get<double>(), 2.4, 1e-9);
  EXPECT_NEAR(ranges[0].get<double>(), 2.4 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(ranges[1080].get<double>(), 2.4 * std::sqrt(2.0), 1e-9);
}

TEST(LookoutDetect, BadPosesAreReportedAndTheRestGoOn) {
  TempFolder dir;
  const fs::path poses = dir.path() / "poses.csv";
  // a free pose in the west room, one off the map, one inside the outer wall
  // (x, y in [0, 0.1]), one inside the dividing wall, a free one again
  std::ofstream(poses) << "3,3,0\n-5,-5,0\n0.02,0.02,0\n4.05,1,0\n3,3,1.57\n";
  const Result r = lookout("detect " + twoRooms() + " --poses " + poses.string() + " --json");
  EXPECT_EQ(r.code, 2) << r.output;
  std::istringstream lines(r.output);
  std::vector<nlohmann::json> objects;
  for (std::string line; std::getline(lines, line);) objects.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(objects.size(), 5u) << r.output;
  EXPECT_FALSE(objects[0].contains("error"));
  EXPECT_TRUE(objects[1].contains("error"));
  EXPECT_TRUE(objects[2].contains("error"));
  EXPECT_TRUE(objects[3].contains("error"));
  EXPECT_FALSE(objects[4].contains("error"));
}

TEST(LookoutDetect, MalformedCsvLineNamesFileAndLine) {
  TempFolder dir;
  const fs::path poses = dir.path() / "poses.csv";
  std::ofstream(poses) << "3,3,0\n3,abc,0\n";
  const Result r = lookout("detect " + twoRooms() + " --poses " + poses.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(poses.string() + ":2:"), std::string::npos) << r.output;
}

}  // namespace
