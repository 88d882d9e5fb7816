// `lookout eval`: the tables' files, the same bytes for any --jobs, and bad
// input exiting 2 with nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "fixtures/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using lookout::testing::lookout;
using lookout::testing::readFile;
using lookout::testing::Result;
using lookout::testing::TempDir;

std::string twoRooms() { return std::string(LOOKOUT_TEST_MAPS_DIR) + "/two_rooms.yaml"; }

TEST(LookoutEval, DetectionWritesTableOneTheSameForAnyJobs) {
  TempDir dir;
  const std::string one = (dir.path() / "one").string(), two = (dir.path() / "two").string();
  Result r = lookout("eval detection " + twoRooms() + " --mazes 1 --maze-size 3 --poses 6 --seed 4 --pictures 0 --jobs 1 --out " + one);
  ASSERT_EQ(r.code, 0) << r.output;
  r = lookout("eval detection " + twoRooms() + " --mazes 1 --maze-size 3 --poses 6 --seed 4 --pictures 0 --jobs 2 --out " + two);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* name : {"table1.md", "table1.csv", "table1.json", "poses.csv"}) {
    EXPECT_EQ(readFile(fs::path(one) / name), readFile(fs::path(two) / name)) << name;
  }
  const nlohmann::json j = nlohmann::json::parse(readFile(fs::path(one) / "table1.json"));
  // two_rooms, then one maze of each of the four styles, then overall: 6 rows; 5 maps x 6 poses.
  ASSERT_EQ(j.size(), 6u);
  EXPECT_EQ(j[0]["set"], "two_rooms");
  EXPECT_EQ(j[5]["set"], "overall");
  EXPECT_EQ(j[5]["poses"], 30);
  EXPECT_TRUE(fs::exists(fs::path(one) / "mazes" / "circular_0.yaml"));
}

TEST(LookoutEval, PassagesWritesTableTwoWithTheConfusion) {
  TempDir dir;
  const Result r = lookout("eval passages " + twoRooms() + " --poses 5 --out " + dir.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(readFile(dir.path() / "table2.json"));
  EXPECT_EQ(j.back()["poses"], 5);
  int total = 0;
  for (const auto& [truth, row] : j.back()["confusion"].items()) {
    for (const auto& [seen, n] : row.items()) total += n.get<int>();
  }
  EXPECT_EQ(total, 5);
  EXPECT_NE(r.output.find("Confusion"), std::string::npos);
}

TEST(LookoutEval, MissingMapExitsTwoAndWritesNothing) {
  TempDir dir;
  const fs::path out = dir.path() / "out";
  const Result r = lookout("eval detection " + twoRooms() + " no_such_map.yaml --mazes 1 --out " + out.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("no_such_map.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(lookout("eval detection " + twoRooms() + " --poses 0 --out " + out.string()).code, 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

// With --seed 4 and one maze of each style of size 3, several of the 30
// poses get the wrong passage (see poses.csv's failed_passage); --pictures 2
// draws the first two of them, named by their poses.csv line.
TEST(LookoutEval, PicturesOfTheFirstFailures) {
  TempDir dir;
  const Result r = lookout("eval passages " + twoRooms() + " --mazes 1 --maze-size 3 --poses 6 --seed 4 --pictures 2 --out " +
                           dir.path().string());
  ASSERT_EQ(r.code, 0) << r.output;
  int pictures = 0;
  for (const auto& entry : fs::directory_iterator(dir.path() / "failures")) {
    EXPECT_EQ(entry.path().extension(), ".png");
    EXPECT_NE(entry.path().filename().string().find("_truth-"), std::string::npos);
    ++pictures;
  }
  EXPECT_EQ(pictures, 2);
}

}  // namespace

namespace {

// two_rooms' left room is x in [0.1, 4.0]: with a box x in [0.5, 3.5] every
// pose lies in it. A malformed line is refused with its file and line, and
// nothing is written.
TEST(LookoutEval, AreasFileConfinesThePoses) {
  TempDir dir;
  const std::string areas = dir.write("areas.csv", "# left room\ntwo_rooms,0.5,0.5,3.5,4.5\n");
  const fs::path out = dir.path() / "out";
  Result r = lookout("eval detection " + twoRooms() + " --areas " + areas + " --poses 20 --pictures 0 --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::istringstream poses(readFile(out / "poses.csv"));
  std::string line;
  std::getline(poses, line);  // the header
  int rows = 0;
  for (; std::getline(poses, line); ++rows) {
    std::stringstream fields(line);
    std::string set, map, x, y;
    std::getline(fields, set, ',');
    std::getline(fields, map, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    EXPECT_GE(std::stod(x), 0.5);
    EXPECT_LE(std::stod(x), 3.5 + 0.05);  // a pose lies in its cell, whose centre is in the box
  }
  EXPECT_EQ(rows, 20);
  const std::string bad = dir.write("bad.csv", "two_rooms,0.5,0.5,3.5,4.5\ntwo_rooms,1,2,three,4\n");
  const fs::path out2 = dir.path() / "out2";
  r = lookout("eval detection " + twoRooms() + " --areas " + bad + " --mazes 1 --out " + out2.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("bad.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(":2"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out2));
}

}  // namespace
