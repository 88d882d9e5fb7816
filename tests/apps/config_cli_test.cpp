// `lookout config`: the resolved scenario and the reference, from the command line.

#include <gtest/gtest.h>

#include <string>

#include "cli_fixture.hpp"
#include "fixtures/temp_dir.hpp"

namespace {

using lookout::testing::lookout;
using lookout::testing::Result;

TEST(ConfigCli, PrintsTheResolvedScenarioWithTheOverridesApplied) {
  // door.yaml's profile is simple and its seed 1; --planner, --seed and --set
  // are written into the text as the run would use them.
  const Result r = lookout(
      "config --print scenarios/library/door.yaml --planner cohan --seed 7 --set planner.teb.human_safety.weight=9 "
      "2>&1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("  profile: cohan\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("  seed: 7\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("    human_safety:\n      min_distance: 0.6\n      weight: 9\n"), std::string::npos)
      << r.output;
  // What it prints is a scenario file: validate accepts it.
  lookout::testing::TempDir dir;
  const std::string file = dir.write("resolved.yaml", r.output);
  EXPECT_EQ(lookout("validate " + file).code, 0);
}

TEST(ConfigCli, ABrokenOverrideIsBadInputNamingTheFlag) {
  const Result r = lookout("config scenarios/library/door.yaml --set planner.teb.band.min_poses=2 2>&1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--set"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("planner.teb.band.min_poses"), std::string::npos) << r.output;
  EXPECT_EQ(lookout("config 2>&1").code, 2);
}

TEST(ConfigCli, ReferenceListsEveryBlock) {
  const Result r = lookout("config --reference 2>&1");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* key : {"`robot.limits.max_forward`", "`robot.sensors.lidar.fov_deg`",
                          "`perception.passages.wall_max_distance`", "`humans[].reaction.evasion`",
                          "`planner.teb.invisible_human.deceleration`", "`simulation.end_on_collision`",
                          "`variation.sensors.lidar_dropout_probability`", "`render.camera`"}) {
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
  }
}

}  // namespace
