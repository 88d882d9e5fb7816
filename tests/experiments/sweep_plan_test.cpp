// The runs of a sweep: their order, their folders, the shards that split
// them, and sweep.json.

#include "lookout/experiments/sweep_plan.hpp"

#include "fixtures/temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace lookout::experiments {
namespace {

// Two scenarios (the first with two profiles, the second with one), a grid
// of 2 x 3 points, 2 seeds: (2 + 1) x 6 x 2 = 36 runs.
SweepPlan twoByThree() {
  SweepPlan plan;
  plan.scenarios = {{"door", "a/door.yaml", "h1", {"smb", "cohan"}}, {"corridor", "a/corridor.yaml", "h2", {"simple"}}};
  plan.grid = {{"planner.teb.invisible_human.weight", {"0", "2"}}, {"robot.radius", {"0.3", "0.34", "0.4"}}};
  plan.seeds = {1, 7};
  return plan;
}

TEST(SweepPlan, RunsComeScenarioThenPointThenProfileThenSeed) {
  const SweepPlan plan = twoByThree();
  const std::vector<GridPoint> points = plan.points();
  ASSERT_EQ(points.size(), 6u);
  // The first axis slowest: (0, 0.3), (0, 0.34), (0, 0.4), (2, 0.3), ...
  EXPECT_EQ(points[1][1].second, "0.34");
  EXPECT_EQ(points[3][0].second, "2");
  EXPECT_EQ(points[3][1].second, "0.3");
  const std::vector<RunKey> runs = plan.runs();
  ASSERT_EQ(runs.size(), 36u);
  // Run 5: door, point 1, profile smb (seeds 1, 7 of smb are runs 4, 5).
  EXPECT_EQ(runs[5].scenario, 0);
  EXPECT_EQ(runs[5].point, 1);
  EXPECT_EQ(runs[5].profile, "smb");
  EXPECT_EQ(runs[5].seed, 7u);
  // door has 6 points x 2 profiles x 2 seeds = 24 runs; run 24 is corridor's first.
  EXPECT_EQ(runs[24].scenario, 1);
  EXPECT_EQ(runs[24].profile, "simple");
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, static_cast<int>(i));
}

TEST(SweepPlan, ShardsSplitTheRunsExactlyOnce) {
  const std::vector<RunKey> runs = twoByThree().runs();
  for (int n : {1, 2, 5, 36, 40}) {
    std::vector<int> owners(runs.size(), 0);
    for (int k = 1; k <= n; ++k) {
      for (const auto& run : runs) owners[run.index] += Shard{k, n}.contains(run.index) ? 1 : 0;
    }
    for (int count : owners) EXPECT_EQ(count, 1) << n << " shards";
  }
}

TEST(SweepPlan, FoldersNameTheRun) {
  const SweepPlan plan = twoByThree();
  EXPECT_EQ(runFolder(plan, plan.runs()[5]), "runs/door/smb/p1_weight=0,radius=0.34/seed-7");
  SweepPlan plain = plan;
  plain.grid.clear();
  EXPECT_EQ(runFolder(plain, plain.runs()[1]), "runs/door/smb/seed-7");
  EXPECT_EQ(pointLabel({}), "");
  // Characters a file name should not hold become '_'.
  EXPECT_EQ(pointLabel({{"robot.goal", "[3, 1]"}}), "goal=[3, 1]");
  plain.grid = {{"robot.goal", {"[3, 1]"}}};
  EXPECT_EQ(runFolder(plain, plain.runs()[0]), "runs/door/smb/p0_goal=_3,_1_/seed-1");
}

TEST(SweepPlan, SweepJsonRoundTripsAndComparesWithoutFilePaths) {
  const SweepPlan plan = twoByThree();
  const lookout::testing::TempDir temp;
  const auto [read, shard] = readPlanJson(temp.write("sweep.json", planJson(plan, Shard{2, 3})));
  EXPECT_TRUE(samePlan(plan, read));
  EXPECT_EQ(shard.index, 2);
  EXPECT_EQ(shard.count, 3);
  EXPECT_EQ(read.runs().size(), 36u);
  SweepPlan moved = plan;
  moved.scenarios[0].file = "elsewhere/door.yaml";
  EXPECT_TRUE(samePlan(plan, moved));
  SweepPlan edited = plan;
  edited.scenarios[0].hash = "h9";
  EXPECT_FALSE(samePlan(plan, edited));
  SweepPlan more = plan;
  more.seeds.push_back(8);
  EXPECT_FALSE(samePlan(plan, more));
}

}  // namespace
}  // namespace lookout::experiments
