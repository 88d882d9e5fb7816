// Whole sweeps on the built-in scenarios: results that do not depend on
// --jobs or on what else runs in the process, shards that merge into the
// same bytes as one sweep, resuming, cancelling, grids, and tables whose
// figures are the runs' own.

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "lookout/experiments/run_results.hpp"
#include "fixtures/scenario_texts.hpp"
#include "fixtures/temp_dir.hpp"
#include "lookout/experiments/sweep_outputs.hpp"
#include "lookout/experiments/sweep_runner.hpp"
#include "lookout/experiments/sweep_tables.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::experiments {
namespace {

namespace fs = std::filesystem;

std::string library(const std::string& name) { return "scenarios/library/" + name + ".yaml"; }

using lookout::testing::readFile;

class SweepTest : public ::testing::Test {
 protected:
  lookout::testing::TempDir temp;
  const fs::path root = temp.path();

  // door and corridor x simple, smb x seeds 1-3: 12 runs.
  static SweepSpec small() {
    SweepSpec spec;
    spec.scenarios = {library("door"), library("corridor")};
    spec.profiles = {"simple", "smb"};
    spec.seeds = {1, 2, 3};
    return spec;
  }

  SweepOutcome sweep(const LoadedSweep& loaded, const std::string& name, int jobs, Shard shard = {}) {
    SweepOptions options;
    options.jobs = jobs;
    options.shard = shard;
    const SweepOutcome outcome = runSweep(loaded, (root / name).string(), options);
    std::vector<RunResult> mine;
    for (const auto& r : readResults(loaded.plan, (root / name).string())) {
      if (shard.contains(r.key.index)) mine.push_back(r);
    }
    writeSweepOutputs(loaded.plan, mine, (root / name).string(), false);
    return outcome;
  }
};

TEST_F(SweepTest, JobsDoNotChangeTheResultsAndEachLogIsTheLoneRunsLog) {
  const LoadedSweep loaded = loadSweep(small());
  const SweepOutcome one = sweep(loaded, "one", 1);
  EXPECT_EQ(one.progress.total, 12);
  EXPECT_EQ(one.progress.done, 12);
  EXPECT_EQ(one.progress.failed, 0);
  sweep(loaded, "two", 2);
  for (const char* table : {"table.md", "table.csv", "table.json"}) {
    EXPECT_EQ(readFile(root / "one" / table), readFile(root / "two" / table)) << table;
  }
  for (const auto& key : loaded.plan.runs()) {
    const fs::path log = fs::path(runFolder(loaded.plan, key)) / "log.csv";
    ASSERT_GT(readFile(root / "one" / log).size(), 1000u) << log;
    EXPECT_EQ(readFile(root / "one" / log), readFile(root / "two" / log)) << log;
  }
  // Corridor, smb, seed 2, run on its own in this thread: the same bytes as
  // in the sweeps, where other episodes ran beside it.
  scenarios::EpisodeOptions options;
  options.planner = "smb";
  options.seed = 2;
  scenarios::Episode episode(scenarios::loadScenario(library("corridor")), options);
  scenarios::CsvLog log((root / "alone.csv").string());
  episode.addObserver(&log);
  episode.run();
  EXPECT_EQ(readFile(root / "alone.csv"), readFile(root / "two/runs/corridor/smb/seed-2/log.csv"));
  // The seeds vary the runs: the three corridor smb logs all differ.
  EXPECT_NE(readFile(root / "two/runs/corridor/smb/seed-1/log.csv"), readFile(root / "alone.csv"));
  EXPECT_NE(readFile(root / "two/runs/corridor/smb/seed-3/log.csv"), readFile(root / "alone.csv"));
}

TEST_F(SweepTest, TheTablesAreTheRunsOwnFigures) {
  const LoadedSweep loaded = loadSweep(small());
  sweep(loaded, "s", 2);
  // The mean, min and max of corridor/smb's min_human_distance_m, worked from
  // its three summary.json files, against table.json's.
  std::vector<double> d;
  for (int seed = 1; seed <= 3; ++seed) {
    const auto j = nlohmann::json::parse(readFile(root / ("s/runs/corridor/smb/seed-" + std::to_string(seed)) / "summary.json"));
    d.push_back(j.at("min_human_distance_m").get<double>());
  }
  const double mean = (d[0] + d[1] + d[2]) / 3.0;
  const double sd = std::sqrt(((d[0] - mean) * (d[0] - mean) + (d[1] - mean) * (d[1] - mean) +
                               (d[2] - mean) * (d[2] - mean)) / 2.0);
  const auto table = nlohmann::json::parse(readFile(root / "s/table.json"));
  ASSERT_EQ(table.at("groups").size(), 4u);  // door simple, door smb, corridor simple, corridor smb
  const auto& group = table.at("groups").at(3);
  EXPECT_EQ(group.at("scenario"), "corridor");
  EXPECT_EQ(group.at("profile"), "smb");
  EXPECT_EQ(group.at("runs"), 3);
  const auto& m = group.at("metrics").at("min_human_distance_m");
  EXPECT_NEAR(m.at("mean").get<double>(), mean, 1e-12);
  EXPECT_NEAR(m.at("sd").get<double>(), sd, 1e-12);
  // t(0.975, 2) = 4.303.
  EXPECT_NEAR(m.at("ci95").at(1).get<double>(), mean + 4.303 * sd / std::sqrt(3.0), 1e-9);
  EXPECT_EQ(m.at("min").get<double>(), std::min({d[0], d[1], d[2]}));
  EXPECT_EQ(m.at("max").get<double>(), std::max({d[0], d[1], d[2]}));
  EXPECT_EQ(group.at("success_rate"), 1.0);
  // Wall-clock figures stay out of the tables.
  EXPECT_FALSE(group.at("metrics").contains("wall_time_s"));
  EXPECT_FALSE(group.at("metrics").contains("planner_ms_median"));
  // runs.csv: a header and a row per run.
  const std::string runs = readFile(root / "s/runs.csv");
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 13);
  EXPECT_NE(runs.find("\n9,corridor,smb,1,ok,goal,1,"), std::string::npos) << runs.substr(0, 400);
}

TEST_F(SweepTest, ShardsMergeIntoTheSameTablesAsOneSweep) {
  const LoadedSweep loaded = loadSweep(small());
  sweep(loaded, "whole", 2);
  for (int k = 1; k <= 3; ++k) {
    const SweepOutcome part = sweep(loaded, "shard" + std::to_string(k), 1, Shard{k, 3});
    EXPECT_EQ(part.progress.total, 4);
  }
  mergeSweeps({(root / "shard1").string(), (root / "shard2").string(), (root / "shard3").string()},
              (root / "merged").string(), false);
  for (const char* table : {"table.md", "table.csv", "table.json"}) {
    EXPECT_EQ(readFile(root / "whole" / table), readFile(root / "merged" / table)) << table;
  }
  // A shard short: the merge names a run that no folder holds.
  try {
    mergeSweeps({(root / "shard1").string(), (root / "shard3").string()}, (root / "partial").string(), false);
    FAIL() << "merged without shard 2";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no folder holds this run"), std::string::npos) << e.what();
  }
  // A folder of another sweep is refused.
  SweepSpec other = small();
  other.seeds = {1, 2};
  sweep(loadSweep(other), "other", 2);
  EXPECT_THROW(mergeSweeps({(root / "whole").string(), (root / "other").string()}, (root / "x").string(), false),
               sim::InputError);
}

TEST_F(SweepTest, ASweepRunAgainSkipsTheCompleteRunsAndRefusesAnotherSweepsFolder) {
  const LoadedSweep loaded = loadSweep(small());
  sweep(loaded, "s", 2);
  const std::string before = readFile(root / "s/table.json");
  // As if killed during the corridor/simple seed-2 run: its summary is
  // missing and a half-written log lies there.
  fs::remove(root / "s/runs/corridor/simple/seed-2/summary.json");
  std::ofstream(root / "s/runs/corridor/simple/seed-2/log.csv.part") << "time,x\n0.0,";
  const SweepOutcome again = sweep(loaded, "s", 2);
  EXPECT_EQ(again.progress.skipped, 11);
  EXPECT_EQ(again.progress.done, 1);
  EXPECT_FALSE(fs::exists(root / "s/runs/corridor/simple/seed-2/log.csv.part"));
  EXPECT_EQ(readFile(root / "s/table.json"), before);
  SweepSpec other = small();
  other.profiles = {"simple"};
  EXPECT_THROW(sweep(loadSweep(other), "s", 2), sim::InputError);
}

TEST_F(SweepTest, ACancelledSweepLeavesOnlyCompleteRuns) {
  const LoadedSweep loaded = loadSweep(small());
  std::atomic<bool> cancel{false};
  SweepOptions options;
  options.jobs = 2;
  options.cancel = &cancel;
  // Cancel once three runs are done: the runs under way stop at their next
  // control step and leave no folder.
  options.progress = [&](const SweepProgress& p) {
    if (p.done >= 3) cancel = true;
  };
  const SweepOutcome outcome = runSweep(loaded, (root / "c").string(), options);
  EXPECT_TRUE(outcome.cancelled);
  EXPECT_GE(outcome.progress.done, 3);
  EXPECT_LT(outcome.progress.done, 12);
  int complete = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root / "c")) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".part"), std::string::npos) << entry.path();
    if (name == "summary.json") {
      ++complete;
      EXPECT_TRUE(fs::exists(entry.path().parent_path() / "log.csv"));
    }
    if (name == "log.csv") {
      EXPECT_TRUE(fs::exists(entry.path().parent_path() / "summary.json")) << entry.path();
    }
  }
  EXPECT_EQ(complete, outcome.progress.done);
  // Going on finishes the rest.
  options.cancel = nullptr;
  options.progress = nullptr;
  const SweepOutcome rest = runSweep(loaded, (root / "c").string(), options);
  EXPECT_EQ(rest.progress.skipped + rest.progress.done, 12);
}

TEST_F(SweepTest, AGridSetsTheScenarioKeyAtEachPoint) {
  SweepSpec spec;
  spec.scenarios = {library("door")};
  spec.profiles = {"simple"};
  spec.seeds = {1};
  spec.canonical = true;
  // The robot's top speed, 0.35 and 0.7 m/s: the slow run takes longer.
  spec.grid = {parseGridAxis("robot.limits.max_forward=0.35,0.7")};
  const LoadedSweep loaded = loadSweep(spec);
  EXPECT_EQ(loaded.scenarios[0][0].robot.limits.max_forward, 0.35);
  EXPECT_EQ(loaded.scenarios[0][1].robot.limits.max_forward, 0.7);
  sweep(loaded, "g", 2);
  const auto table = nlohmann::json::parse(readFile(root / "g/table.json"));
  const double slow = table["groups"][0]["metrics"]["time_to_goal_s"]["mean"];
  const double fast = table["groups"][1]["metrics"]["time_to_goal_s"]["mean"];
  EXPECT_EQ(table["groups"][0]["grid"]["robot.limits.max_forward"], "0.35");
  // At most 0.35 m/s over at least 8.7 m: at least 24.9 s; the canonical
  // run at 0.7 m/s took 14.5 s.
  EXPECT_GT(slow, 24.8);
  EXPECT_NEAR(fast, 14.5, 1e-9);
  // A value the scenario refuses is bad input, named at the grid.
  spec.grid = {parseGridAxis("robot.limits.max_forward=0.5,-1")};
  try {
    loadSweep(spec);
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.file(), "--grid");
    EXPECT_EQ(e.key(), "robot.limits.max_forward");
  }
}

TEST_F(SweepTest, AVariationWithNoClearStartAtSomeSeedIsBadInputBeforeTheSweep) {
  // The human's start disc is all wall but 1/7854 of it (see the fixture).
  const fs::path file = root / "cells.yaml";
  std::ofstream(file) << lookout::testing::unplaceableHumanScenario();
  SweepSpec spec;
  spec.scenarios = {file.string()};
  spec.seeds = {1, 2};
  try {
    loadSweep(spec);
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_EQ(e.line(), 17);
    EXPECT_EQ(e.rule().rfind("at seed 1: ", 0), 0u) << e.what();
  }
  spec.canonical = true;  // nothing drawn: nothing to refuse
  EXPECT_NO_THROW(loadSweep(spec));
}

TEST_F(SweepTest, TheCorridorOrderingHoldsOverVariedSeeds) {
  // The paper's Table III as a sweep of the varied corridor (start discs,
  // walking speed, trigger distance, reaction, 3 cm tracking noise), seeds
  // 1-10. When this was written the means were smb 0.86, cohan 1.02,
  // cohan-invisible 1.22 m (seeds 1-20); each is asked to win by 5 cm, every
  // run to reach the goal with no collision.
  SweepSpec spec;
  spec.scenarios = {library("corridor")};
  spec.profiles = {"smb", "cohan", "cohan-invisible"};
  spec.seeds = parseSeeds("1-10", "test");
  const LoadedSweep loaded = loadSweep(spec);
  sweep(loaded, "t3", 2);
  const auto groups = groupStats(readResults(loaded.plan, (root / "t3").string()));
  ASSERT_EQ(groups.size(), 3u);
  for (const auto& g : groups) {
    EXPECT_EQ(g.runs, 10) << g.profile;
    EXPECT_EQ(g.success_rate, 1.0) << g.profile;
    EXPECT_EQ(g.collision_rate, 0.0) << g.profile;
  }
  const double smb = groups[0].find("min_human_distance_m")->mean;
  const double cohan = groups[1].find("min_human_distance_m")->mean;
  const double invisible = groups[2].find("min_human_distance_m")->mean;
  std::printf("corridor, 10 varied seeds: smb %.3f, cohan %.3f, cohan-invisible %.3f m\n", smb, cohan, invisible);
  EXPECT_GT(cohan, smb + 0.05);
  EXPECT_GT(invisible, cohan + 0.05);
}

}  // namespace
}  // namespace lookout::experiments
