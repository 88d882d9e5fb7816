// The command line's conventions (issue 14, item 4): --version, an unknown
// command named, --planner errors naming the command line, run --json,
// --out holding an earlier run (refused; --force replaces it), the resolved
// scenario that runs again to the same log, the progress line cleared before
// the summary, validate's warnings, and a stop by signal during a video.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "fixtures/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using lookout::testing::lookout;
using lookout::testing::lookoutBinary;
using lookout::testing::Result;
using lookout::testing::shell;
using lookout::testing::TempDir;

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(RunOptions, VersionNamesTheVersionAndCommit) {
  const Result r = lookout("--version");
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("lookout 0.1 (commit ", 0), 0u) << r.output;
}

TEST(RunOptions, AnUnknownCommandIsNamed) {
  const Result r = lookout("walk scenarios/library/door.yaml");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("error: unknown command 'walk' (known: run, validate"), std::string::npos) << r.output;
}

TEST(RunOptions, ABadPlannerBlamesTheCommandLineNotTheFile) {
  TempDir dir;
  const Result r = lookout("run scenarios/library/door.yaml --planner nope --out " + (dir.path() / "o").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("error: --planner: unknown planner profile 'nope'"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("door.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "o"));
}

TEST(RunOptions, JsonPrintsTheSummaryThatIsWritten) {
  TempDir dir;
  const Result r = lookout("run scenarios/library/door.yaml --json --out " + dir.path().string() + "/o");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, readAll(dir.path() / "o" / "summary.json"));
  const nlohmann::json summary = nlohmann::json::parse(r.output);
  EXPECT_EQ(summary["schema_version"], 2);
  EXPECT_EQ(summary["scenario"], "door");
  EXPECT_EQ(summary["scenario_hash"].get<std::string>().size(), 16u);
  // Rounded: 14.7 s (1,470 steps of 0.01 s), not 14.700000000000001.
  EXPECT_EQ(r.output.find("00000000"), std::string::npos) << r.output;
}

TEST(RunOptions, AnEarlierRunIsRefusedThenReplacedWithForce) {
  TempDir dir;
  const fs::path out = dir.path() / "o";
  ASSERT_EQ(lookout("run scenarios/library/door.yaml --quiet --out " + out.string()).code, 0);
  // As if the earlier run had also written a video into the folder.
  nlohmann::json earlier = nlohmann::json::parse(readAll(out / "summary.json"));
  earlier["files"].push_back("door.mp4");
  std::ofstream(out / "summary.json") << earlier.dump(2);
  std::ofstream(out / "door.mp4") << "video";
  std::ofstream(out / "notes.txt") << "mine\n";

  Result r = lookout("run scenarios/library/door.yaml --quiet --planner cohan --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(out.string() + ": --out: holds an earlier run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(nlohmann::json::parse(readAll(out / "summary.json"))["planner"], "simple");  // untouched

  r = lookout("run scenarios/library/door.yaml --quiet --planner cohan --force --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(readAll(out / "summary.json"));
  EXPECT_EQ(summary["planner"], "cohan");
  EXPECT_FALSE(fs::exists(out / "door.mp4"));  // the earlier run's, gone
  EXPECT_TRUE(fs::exists(out / "notes.txt"));  // the user's, kept
  EXPECT_EQ(summary["files"], nlohmann::json({"distance.png", "log.csv", "path.png", "scenario.resolved.yaml",
                                               "speed.png", "summary.json"}));
}

TEST(RunOptions, TheResolvedScenarioRunsAgainToTheSameLog) {
  TempDir dir;
  const std::string first = (dir.path() / "first").string();
  const std::string again = (dir.path() / "again").string();
  ASSERT_EQ(lookout("run scenarios/library/corridor.yaml --quiet --planner cohan-invisible --seed 7 "
                    "--set planner.teb.invisible_human.weight=3 --out " + first).code, 0);
  const Result r = lookout("run " + first + "/scenario.resolved.yaml --quiet --out " + again);
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string log = readAll(fs::path(first) / "log.csv");
  EXPECT_GT(log.size(), 1000u);
  EXPECT_EQ(log, readAll(fs::path(again) / "log.csv"));
  const auto a = nlohmann::json::parse(readAll(fs::path(first) / "summary.json"));
  const auto b = nlohmann::json::parse(readAll(fs::path(again) / "summary.json"));
  EXPECT_EQ(a["scenario_hash"], b["scenario_hash"]);
  EXPECT_EQ(b["planner"], "cohan-invisible");
  EXPECT_EQ(b["seed"], 7);
  EXPECT_EQ(a["min_time_to_collision_s"], b["min_time_to_collision_s"]);
}

TEST(RunOptions, TheProgressLineIsClearedBeforeTheSummary) {
  // `script` gives the run a terminal, where the progress line shows (after
  // a second of wall time): a crawling robot for 300 simulated seconds (a few seconds of wall time even on
  // a fast machine: 60 s ran in under one at 62x).
  TempDir dir;
  const Result r = shell("script -qec '" + lookoutBinary() +
                         " run scenarios/library/corridor.yaml --planner cohan-invisible --set simulation.time_limit=300"
                         " --set robot.limits.max_forward=0.05 --out " + (dir.path() / "o").string() + "' /dev/null");
  ASSERT_EQ(r.code, 0) << r.output;
  const size_t last_progress = r.output.rfind("simulated ");
  const size_t summary = r.output.find("corridor [cohan-invisible");
  ASSERT_NE(last_progress, std::string::npos) << r.output;
  ASSERT_NE(summary, std::string::npos) << r.output;
  const size_t cleared = r.output.find("\r" + std::string(60, ' ') + "\r", last_progress);
  EXPECT_LT(last_progress, cleared);
  EXPECT_LT(cleared, summary) << r.output;
}

TEST(RunOptions, ValidateWarnsAndStrictMakesWarningsErrors) {
  TempDir dir;
  const fs::path file = dir.path() / "no_yaw.yaml";
  std::ofstream(file) << "map:\n  walls:\n    - segment: {from: [0, 0], to: [6, 0]}\n"
                         "    - segment: {from: [0, 6], to: [6, 6]}\nrobot:\n  start: [3, 3]\n  goal: [4, 4]\n";
  Result r = lookout("validate " + file.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: " + file.string() + ":6: robot.start: no yaw given"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(": ok (0 humans, planner simple, 1 warning)"), std::string::npos) << r.output;
  r = lookout("validate --strict " + file.string());
  EXPECT_EQ(r.code, 2) << r.output;
}

TEST(RunOptions, ANoPathRunStillMeasuresTheScenariosHumans) {
  // The corpus's room split by a wall: the goal is out of reach, the run
  // ends at its first step. The person at (2, 0.6) is still measured at the
  // start: from the robot at (0.8, 1.5), sqrt(1.2^2 + 0.9^2) = 1.5 m.
  TempDir dir;
  const Result r = lookout("run tests/corpus/cases/w_goal_unreachable.yaml --out " + (dir.path() / "o").string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("did not reach the goal (no_path)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("min human distance 1.50 m (clearance 0.86 m)"), std::string::npos) << r.output;
  const nlohmann::json summary = nlohmann::json::parse(readAll(dir.path() / "o" / "summary.json"));
  EXPECT_EQ(summary["humans"].size(), 1u);
  EXPECT_EQ(summary["min_human_distance_m"], 1.5);
  EXPECT_EQ(summary["shortest_path_length_m"], nullptr);
}

TEST(RunOptions, SigtermDuringAVideoLeavesNoPartFilesAndNoFfmpeg) {
  TempDir dir;
  const fs::path out = dir.path() / "o";
  const Result r = shell("timeout --preserve-status -s TERM 3 " + lookoutBinary() +
                         " run scenarios/library/corridor.yaml --quiet --set robot.limits.max_forward=0.01"
                         " --set simulation.time_limit=3000 --set render.width=64 --set render.height=64"
                         " --video " + (dir.path() / "v.mp4").string() + " --out " + out.string());
  EXPECT_EQ(r.code, 143) << r.output;
  for (const auto& entry : fs::directory_iterator(dir.path())) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".part"), std::string::npos) << name;
    EXPECT_EQ(name.find(".ffmpeg.log"), std::string::npos) << name;
  }
  EXPECT_FALSE(fs::exists(dir.path() / "v.mp4"));
  EXPECT_FALSE(fs::exists(out));
  // No ffmpeg left writing into the folder.
  EXPECT_NE(shell("pgrep -f '[f]fmpeg .*" + dir.path().string() + "'").code, 0);
}

}  // namespace
