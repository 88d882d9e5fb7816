// `lookout maze`: every style writes a map that `lookout detect` and
// `lookout run` load; bad options exit 2 naming the option and write nothing.

#include <gtest/gtest.h>

#include <filesystem>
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

TEST(LookoutMaze, EveryStyleLoadsInDetect) {
  TempDir dir;
  for (const std::string style : {"rectangular", "hexagonal", "honeycomb", "circular"}) {
    const std::string map = (dir.path() / (style + ".yaml")).string();
    const Result made = lookout("maze --style " + style + " --size 3 --seed 5 --out " + map);
    ASSERT_EQ(made.code, 0) << made.output;
    EXPECT_TRUE(fs::exists(dir.path() / (style + ".pgm")));
    // Cell 0's centre: (0.75, 0.75) for the squares; the others are centred
    // on the origin, and circular's cell 0 is the centre disc. A hexagonal
    // maze of side 3 has no cell at the origin (six triangles meet there), so
    // its pose is the centroid of the first triangle kept, found below.
    std::string pose = style == "rectangular" ? "0.75,0.75,0" : "0,0,0";
    if (style == "hexagonal") pose = "1.299038,0.75,0";  // centroid of the triangle (0,0), (2.598,0), (1.299,2.25)
    const Result seen = lookout("detect " + map + " --pose " + pose + " --json");
    EXPECT_EQ(seen.code, 0) << style << ": " << seen.output;
  }
}

TEST(LookoutMaze, SameSeedSameBytes) {
  TempDir dir;
  const std::string a = (dir.path() / "a.yaml").string(), b = (dir.path() / "b.yaml").string();
  ASSERT_EQ(lookout("maze --style circular --size 4 --seed 9 --out " + a).code, 0);
  ASSERT_EQ(lookout("maze --style circular --size 4 --seed 9 --out " + b).code, 0);
  EXPECT_EQ(readFile(dir.path() / "a.pgm"), readFile(dir.path() / "b.pgm"));
}

TEST(LookoutMaze, LoadsInRun) {
  TempDir dir;
  const std::string map = (dir.path() / "maze.yaml").string();
  ASSERT_EQ(lookout("maze --width 3 --height 3 --seed 2 --out " + map).code, 0);
  const std::string scenario = dir.write("maze_run.yaml", R"(map:
  file: maze.yaml
robot:
  start: [0.75, 0.75, 0]
  goal: [3.75, 3.75]
  radius: 0.34
planner:
  profile: simple
simulation:
  time_limit: 2
)");
  const Result r = lookout("run " + scenario + " --out " + (dir.path() / "out").string() + " --quiet");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir.path() / "out" / "summary.json"));
}

TEST(LookoutMaze, BadOptionsExitTwoAndWriteNothing) {
  TempDir dir;
  const std::string map = (dir.path() / "m.yaml").string();
  Result r = lookout("maze --style spiral --out " + map);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--style"), std::string::npos) << r.output;
  r = lookout("maze --cell 0.9 --out " + map);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--cell"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("0.8 m"), std::string::npos) << r.output;
  r = lookout("maze --out " + (dir.path() / "m.png").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

}  // namespace
