// The real building (tests/scenarios/real_maps/): the hospital
// section's main corridor, 38 m end to end, 1.9 m wide, one person pacing in
// it between x = 21 and 23.3. The map is Stage's (GPL-2.0) in ../shared/maps,
// which CI has and a user's checkout may not: without it the tests skip.
//
// What holds today (README, "On a real building", seeds 1-20): smb and cohan
// reach the goal in every run, by her, without touching a wall (smb in
// 64 s, cohan 94 s, against 56 s with nobody there). `simple` (held, pulling
// over, while she paces back before she is past) and cohan-invisible (Pass
// Through at every side door) do not yet, and are not asserted here.

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"

namespace lookout::scenarios {
namespace {

namespace fs = std::filesystem;

const fs::path kRealMaps = fs::path(LOOKOUT_SOURCE_DIR) / "tests" / "scenarios" / "real_maps";
const fs::path kHospitalMap = fs::path(LOOKOUT_SOURCE_DIR) / ".." / "shared" / "maps" / "hospital_section.yaml";

TEST(RealMaps, TheBandProfilesGetByThePacingPersonInTheHospitalCorridor) {
  if (!fs::exists(kHospitalMap)) GTEST_SKIP() << "no ../shared/maps/hospital_section.yaml in this checkout";
  for (const char* profile : {"smb", "cohan"}) {
    for (const std::uint64_t seed : {1ull, 2ull}) {
      EpisodeOptions options;
      options.planner = profile;
      options.seed = seed;
      SCOPED_TRACE(std::string(profile) + " seed " + std::to_string(seed));
      const Summary s = Episode(loadScenario((kRealMaps / "hospital_corridor.yaml").string()), options).run();
      EXPECT_TRUE(s.reached_goal);
      // Empty, both take 56 s for the 38 m; the 20 runs with her took at most
      // 80 s (smb) and 140 s (cohan).
      EXPECT_LT(s.time_to_goal_s, 150.0);
      EXPECT_EQ(s.contacts.robot_wall, 0);
    }
  }
}

// The empty control: cohan drives the 38 m at up to 0.7 m/s (54 s at that
// speed; 56 s measured), cohan-invisible is held at 0.3 m/s past the side
// doors (128.5 s measured, the cost of caution the issue asks to bring
// within 25 % of cohan's) but never slower than the cap itself: 38 m at
// 0.3 m/s is 127 s, and the two turns and the start add a few seconds.
TEST(RealMaps, TheEmptyHospitalCorridorTakesNoLongerThanItsSpeedLimits) {
  if (!fs::exists(kHospitalMap)) GTEST_SKIP() << "no ../shared/maps/hospital_section.yaml in this checkout";
  double cohan = 0.0, invisible = 0.0;
  for (const char* profile : {"cohan", "cohan-invisible"}) {
    EpisodeOptions options;
    options.planner = profile;
    options.seed = 1;
    const Summary s = Episode(loadScenario((kRealMaps / "hospital_corridor_empty.yaml").string()), options).run();
    ASSERT_TRUE(s.reached_goal) << profile;
    EXPECT_EQ(s.contacts.robot_wall, 0) << profile;
    (std::string(profile) == "cohan" ? cohan : invisible) = s.time_to_goal_s;
  }
  EXPECT_LT(cohan, 60.0);
  EXPECT_LT(invisible, 135.0);
}

}  // namespace
}  // namespace lookout::scenarios
