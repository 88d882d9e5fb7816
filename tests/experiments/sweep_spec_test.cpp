// The sweep's own syntax: seeds, grid axes, shards and the sweep file, with
// errors that name where they were written.

#include "lookout/experiments/sweep_spec.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lookout/experiments/sweep_plan.hpp"
#include "fixtures/temp_dir.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::experiments {
namespace {

using Seeds = std::vector<std::uint64_t>;

TEST(SweepSpec, SeedsAreRangesAndLists) {
  EXPECT_EQ(parseSeeds("1-3", "--seeds"), (Seeds{1, 2, 3}));
  EXPECT_EQ(parseSeeds("7", "--seeds"), (Seeds{7}));
  EXPECT_EQ(parseSeeds("5,1-2, 9", "--seeds"), (Seeds{5, 1, 2, 9}));
  for (const char* bad : {"3-1", "1,1", "1-3,2", "a", "", "1,,2", "-4", "1.5"}) {
    EXPECT_THROW(parseSeeds(bad, "--seeds"), sim::InputError) << bad;
  }
}

TEST(SweepSpec, GridAxesSplitAtTopLevelCommas) {
  const GridAxis a = parseGridAxis("planner.teb.invisible_human.weight=0,2,10");
  EXPECT_EQ(a.key, "planner.teb.invisible_human.weight");
  EXPECT_EQ(a.values, (std::vector<std::string>{"0", "2", "10"}));
  EXPECT_EQ(a.file, "--grid");
  const GridAxis b = parseGridAxis("robot.goal=[3, 1],[4, 1]");
  EXPECT_EQ(b.values, (std::vector<std::string>{"[3, 1]", "[4, 1]"}));
  for (const char* bad : {"weight", "=1,2", "weight=", "weight=1,,2"}) {
    EXPECT_THROW(parseGridAxis(bad), sim::InputError) << bad;
  }
}

TEST(SweepSpec, ShardsAreKOfN) {
  const Shard s = parseShard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  // Run indices 1, 6, 11 are shard 2 of 5 (index modulo 5 is 1).
  EXPECT_TRUE(s.contains(1));
  EXPECT_TRUE(s.contains(11));
  EXPECT_FALSE(s.contains(2));
  for (const char* bad : {"0/3", "4/3", "2", "a/b", "1/0", "/3", "-1/3"}) {
    EXPECT_THROW(parseShard(bad), sim::InputError) << bad;
  }
}

class SweepFile : public ::testing::Test {
 protected:
  lookout::testing::TempDir temp;
  const std::filesystem::path dir = temp.path();
  std::string write(const std::string& text) {
    const std::string path = (dir / "sweep.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
};

TEST_F(SweepFile, ReadsEveryPart) {
  const SweepSpec spec = readSweepFile(write(R"(scenarios: [a.yaml, ../b.yaml]
planners: [smb, cohan]
seeds: 1-3
grid:
  planner.teb.invisible_human.weight: [0, 2.5]
  robot.goal: [[3, 1], [4, 1]]
canonical: true
)"));
  ASSERT_EQ(spec.scenarios.size(), 2u);
  // Relative to the sweep file's folder.
  EXPECT_EQ(spec.scenarios[0], (dir / "a.yaml").lexically_normal().string());
  EXPECT_EQ(spec.scenarios[1], (dir.parent_path() / "b.yaml").lexically_normal().string());
  EXPECT_EQ(spec.profiles, (std::vector<std::string>{"smb", "cohan"}));
  EXPECT_EQ(spec.seeds, (Seeds{1, 2, 3}));
  ASSERT_EQ(spec.grid.size(), 2u);
  EXPECT_EQ(spec.grid[0].values, (std::vector<std::string>{"0", "2.5"}));
  EXPECT_EQ(spec.grid[0].line, 5);
  EXPECT_EQ(spec.grid[1].values, (std::vector<std::string>{"[3, 1]", "[4, 1]"}));
  EXPECT_TRUE(spec.canonical);
  EXPECT_EQ(readSweepFile(write("scenarios: [a.yaml]\nseeds: [4, 2]\n")).seeds, (Seeds{4, 2}));
}

TEST_F(SweepFile, ErrorsNameTheLine) {
  const auto error = [&](const std::string& text) {
    try {
      readSweepFile(write(text));
    } catch (const sim::InputError& e) {
      return std::to_string(e.line()) + " " + e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("scenarios: [a.yaml]\nplaners: [smb]\n"), "2 planers");
  EXPECT_EQ(error("scenarios: [a.yaml]\nseeds: 5-1\n"), "2 seeds");
  EXPECT_EQ(error("scenarios: [a.yaml]\ngrid:\n  weight: []\n"), "3 grid.weight");
  EXPECT_EQ(error("scenarios: [a.yaml]\nplanners: [teleport]\n"), "2 planners");
  EXPECT_EQ(error("seeds: 1\nplanners: [smb]\n"), "1 scenarios");  // the mapping that lacks it
  EXPECT_EQ(error("scenarios: [a.yaml, a.yaml]\n"), "1 scenarios");
}

}  // namespace
}  // namespace lookout::experiments
