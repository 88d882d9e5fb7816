// `lookout sweep`, `lookout sweep merge` and `lookout run --canonical/--set`
// as a user meets them: the files written, exit codes, Ctrl-C and resuming.

#include <gtest/gtest.h>

#include <unistd.h>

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
using lookout::testing::lookoutBinary;
using lookout::testing::Result;
using lookout::testing::shell;

using lookout::testing::readFile;

class SweepCli : public ::testing::Test {
 protected:
  lookout::testing::TempDir temp;
  const fs::path dir = temp.path();
  std::string out(const std::string& name) const { return (dir / name).string(); }
};

TEST_F(SweepCli, ASweepWritesItsTablesPlotsAndRuns) {
  const Result r = lookout("sweep scenarios/library/door.yaml --planner simple,smb --seeds 1-2 --jobs 2 --out " +
                           out("s"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("4 runs (4 run now, 0 done before, 0 failed)"), std::string::npos) << r.output;
  for (const char* file : {"sweep.json", "runs.csv", "table.md", "table.csv", "table.json",
                           "min_human_distance_m.png", "time_to_goal_s.png", "runs/door/smb/seed-2/summary.json",
                           "runs/door/smb/seed-2/log.csv"}) {
    EXPECT_TRUE(fs::exists(dir / "s" / file)) << file;
  }
  const std::string md = readFile(dir / "s/table.md");
  EXPECT_NE(md.find("## door"), std::string::npos) << md;
  EXPECT_NE(md.find("| smb | 2 | 100 % | 0 % | 0 % |"), std::string::npos) << md;
  // Run again: nothing left to do, the same tables.
  const std::string table = readFile(dir / "s/table.csv");
  const Result again = lookout("sweep scenarios/library/door.yaml --planner simple,smb --seeds 1-2 --quiet --out " +
                               out("s"));
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(again.output, "");
  EXPECT_EQ(readFile(dir / "s/table.csv"), table);
}

TEST_F(SweepCli, RunPlotsAndVideosAreWrittenPerRunWhenAsked) {
  // Two episodes drawn at once (OSMesa contexts on two threads, drawn one at a time).
  const Result r = lookout("sweep scenarios/library/door.yaml --planner simple --seeds 1-2 --jobs 2 --run-plots "
                           "--videos --quiet --no-plots --out " + out("v"));
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* seed : {"seed-1", "seed-2"}) {
    for (const char* file : {"path.png", "distance.png", "speed.png", "video.mp4", "log.csv", "summary.json"}) {
      const fs::path path = dir / "v/runs/door/simple" / seed / file;
      EXPECT_TRUE(fs::exists(path) && fs::file_size(path) > 500) << path;
    }
  }
  EXPECT_FALSE(fs::exists(dir / "v/min_human_distance_m.png"));  // --no-plots
}

TEST_F(SweepCli, ASweepFileRunsLikeItsFlags) {
  const fs::path spec = dir / "sweep.yaml";
  std::ofstream(spec) << "scenarios: [" << fs::absolute("scenarios/library/door.yaml").string()
                      << "]\nplanners: [simple]\nseeds: 1-2\n";
  ASSERT_EQ(lookout("sweep --spec " + spec.string() + " --quiet --out " + out("a")).code, 0);
  ASSERT_EQ(lookout("sweep scenarios/library/door.yaml --planner simple --seeds 1-2 --quiet --out " + out("b")).code, 0);
  EXPECT_EQ(readFile(dir / "a/table.csv"), readFile(dir / "b/table.csv"));
  const Result both = lookout("sweep scenarios/library/door.yaml --spec " + spec.string() + " --out " + out("c"));
  EXPECT_EQ(both.code, 2) << both.output;
}

TEST_F(SweepCli, BadInputExitsTwoBeforeAnyRun) {
  struct Case {
    const char* arguments;
    const char* message;
  };
  const Case cases[] = {
      {"scenarios/library/door.yaml --planner teleport", "unknown planner profile 'teleport'"},
      {"scenarios/library/door.yaml --seeds 5-1", "runs backwards"},
      {"scenarios/library/door.yaml --grid robot.wheels=2,4", "--grid: robot.wheels: unknown key"},
      {"scenarios/library/door.yaml --grid robot.radius=0.3,-1", "--grid: robot.radius"},
      {"scenarios/library/door.yaml --shard 3/2", "--shard"},
      {"scenarios/library/door.yaml --jobs 0", "--jobs"},
      {"scenarios/library/nowhere.yaml", "no such scenario file"},
      {"scenarios/library/door.yaml scenarios/library/door.yaml", "given twice"},
  };
  for (const Case& c : cases) {
    const Result r = lookout(std::string("sweep ") + c.arguments + " --out " + out("bad"));
    EXPECT_EQ(r.code, 2) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.arguments << "\n" << r.output;
    EXPECT_FALSE(fs::exists(dir / "bad" / "runs")) << c.arguments;
  }
  const Result no_out = lookout("sweep scenarios/library/door.yaml");
  EXPECT_EQ(no_out.code, 2) << no_out.output;
}

TEST_F(SweepCli, ShardsMergeToTheUnshardedTables) {
  const std::string args = "sweep scenarios/library/door.yaml scenarios/library/corridor.yaml --planner simple --seeds 1-2 --quiet";
  ASSERT_EQ(lookout(args + " --out " + out("whole")).code, 0);
  ASSERT_EQ(lookout(args + " --shard 1/2 --out " + out("s1")).code, 0);
  ASSERT_EQ(lookout(args + " --shard 2/2 --out " + out("s2")).code, 0);
  const Result merge = lookout("sweep merge " + out("s1") + " " + out("s2") + " --out " + out("merged"));
  ASSERT_EQ(merge.code, 0) << merge.output;
  for (const char* file : {"table.md", "table.csv", "table.json", "min_human_distance_m.png", "time_to_goal_s.png"}) {
    EXPECT_EQ(readFile(dir / "whole" / file), readFile(dir / "merged" / file)) << file;
  }
  const Result short_merge = lookout("sweep merge " + out("s1") + " --out " + out("short"));
  EXPECT_EQ(short_merge.code, 2) << short_merge.output;
  EXPECT_NE(short_merge.output.find("no folder holds this run"), std::string::npos) << short_merge.output;
}

TEST_F(SweepCli, CtrlCStopsCleanlyAndTheSameCommandGoesOn) {
  // 60 corridor runs take about 15 s; SIGINT after 4 s stops the runs under
  // way at their next control step and exits 130, with no table written.
  const std::string args =
      "sweep scenarios/library/corridor.yaml --planner smb,cohan,cohan-invisible --seeds 1-20 --jobs 2 --quiet --no-plots --out " +
      out("c");
  const Result stopped = shell("timeout --preserve-status -s INT 4 " + lookoutBinary() + " " + args);
  ASSERT_EQ(stopped.code, 130) << stopped.output;
  EXPECT_NE(stopped.output.find("interrupted:"), std::string::npos) << stopped.output;
  EXPECT_FALSE(fs::exists(dir / "c/table.md"));
  int complete = 0;
  for (const auto& entry : fs::recursive_directory_iterator(dir / "c")) {
    EXPECT_EQ(entry.path().filename().string().find(".part"), std::string::npos) << entry.path();
    if (entry.path().filename() == "summary.json") ++complete;
  }
  EXPECT_GT(complete, 0);
  EXPECT_LT(complete, 60);
  const Result rest = lookout(args.substr(0, args.find(" --quiet")) + " --no-plots --out " + out("c"));
  ASSERT_EQ(rest.code, 0) << rest.output;
  EXPECT_NE(rest.output.find(std::to_string(complete) + " done before"), std::string::npos) << rest.output;
  const nlohmann::json table = nlohmann::json::parse(readFile(dir / "c/table.json"));
  for (const auto& group : table["groups"]) EXPECT_EQ(group["runs"], 20);
}

TEST_F(SweepCli, RunCanonicalIgnoresTheSeedsVariationAndSetOverridesAKey) {
  ASSERT_EQ(lookout("run scenarios/library/corridor.yaml --planner smb --canonical --seed 1 --quiet --out " + out("c1")).code, 0);
  ASSERT_EQ(lookout("run scenarios/library/corridor.yaml --planner smb --canonical --seed 2 --quiet --out " + out("c2")).code, 0);
  ASSERT_EQ(lookout("run scenarios/library/corridor.yaml --planner smb --seed 2 --quiet --out " + out("v2")).code, 0);
  // The corridor's only noise as written is the lidar's, which smb's band
  // never sees: canonical runs repeat whatever the seed; a varied one does not.
  EXPECT_EQ(readFile(dir / "c1/log.csv"), readFile(dir / "c2/log.csv"));
  EXPECT_NE(readFile(dir / "c2/log.csv"), readFile(dir / "v2/log.csv"));
  const nlohmann::json canonical = nlohmann::json::parse(readFile(dir / "c1/summary.json"));
  EXPECT_NEAR(canonical["min_human_distance_m"].get<double>(), 0.723, 0.0005);  // README's figure
  // --set: the robot limited to 0.35 m/s takes longer than the 21.2 s at 0.7 m/s.
  const Result set = lookout("run scenarios/library/corridor.yaml --planner smb --canonical --set robot.limits.max_forward=0.35 --quiet --out " + out("slow"));
  ASSERT_EQ(set.code, 0) << set.output;
  EXPECT_GT(nlohmann::json::parse(readFile(dir / "slow/summary.json"))["time_to_goal_s"].get<double>(), 30.0);
  const Result bad = lookout("run scenarios/library/corridor.yaml --set robot.radius --out " + out("bad"));
  EXPECT_EQ(bad.code, 2) << bad.output;
}

}  // namespace
