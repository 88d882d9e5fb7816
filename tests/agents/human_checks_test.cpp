// A human the model cannot use is refused with the key that is wrong.

#include "lookout/agents/human_checks.hpp"

#include <gtest/gtest.h>

#include "lookout/agents/triggers/robot_within.hpp"
#include "agents_fixture.hpp"
#include "lookout/sim/config_error.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::agents {
namespace {

// The key that checkHuman refuses, "" when it accepts: the field of a
// sim::ConfigError (a key of the human's field list) or the key of a
// sim::InputError (the route, the trigger, the map).
std::string refusedKey(const HumanConfig& human, const sim::DistanceField& field) {
  try {
    checkHuman(human, 2, field);
  } catch (const sim::ConfigError& e) {
    return e.field();
  } catch (const sim::InputError& e) {
    return e.key();
  }
  return "";
}

TEST(HumanChecks, RefusesAStartOrWaypointOverlappingAWall) {
  // A wall at x in [2, 2.1): a 0.3 m disc fits at x = 1.7 (clearance 0.3
  // from the face at 2.0) but not at x = 1.75 (0.25).
  sim::OccupancyGrid grid = testing::freeGrid(4.0, 2.0, 0.1, {0.0, 0.0});
  testing::fillBox(grid, {2.0, 0.0}, {2.1, 2.0});
  const sim::DistanceField field(grid);
  EXPECT_EQ(refusedKey(testing::walker({1.7, 1.0}, {{0.5, 1.0}}), field), "");
  EXPECT_EQ(refusedKey(testing::walker({1.75, 1.0}, {{0.5, 1.0}}), field), "humans[2].start");
  EXPECT_EQ(refusedKey(testing::walker({0.5, 1.0}, {{1.0, 1.0}, {1.8, 1.0}}), field), "humans[2].route[1]");
  // Inside the wall itself.
  EXPECT_EQ(refusedKey(testing::walker({2.05, 1.0}, {}), field), "humans[2].start");
}

TEST(HumanChecks, RefusesValuesTheModelCannotUse) {
  const sim::DistanceField field(testing::freeGrid(4.0, 2.0, 0.1, {0.0, 0.0}));
  HumanConfig h = testing::walker({1.0, 1.0}, {{3.0, 1.0}});
  EXPECT_EQ(refusedKey(h, field), "");
  HumanConfig bad = h;
  bad.radius = 0.0;
  EXPECT_EQ(refusedKey(bad, field), "humans[2].radius");
  bad = h;
  bad.preferred_speed = NAN;
  EXPECT_EQ(refusedKey(bad, field), "humans[2].speed");
  bad = h;
  bad.social.relaxation_time = 0.0;
  EXPECT_EQ(refusedKey(bad, field), "humans[2].reaction.relaxation_time");
  bad = h;
  bad.social.anisotropy = 1.5;
  EXPECT_EQ(refusedKey(bad, field), "humans[2].reaction.anisotropy");
  bad = h;
  bad.route[0].wait_s = -1.0;
  EXPECT_EQ(refusedKey(bad, field), "humans[2].route[0].wait");
  bad = h;
  bad.field_of_view = 7.0;  // more than 2 pi
  EXPECT_EQ(refusedKey(bad, field), "humans[2].reaction.field_of_view_deg");
  bad = h;
  bad.trigger = robotWithin(0.0);  // the robot's centre never reaches the human's
  EXPECT_EQ(refusedKey(bad, field), "humans[2].trigger.robot_within");
}

TEST(HumanChecks, TheFileRulesHoldForAHumanBuiltInCode) {
  // The reader and checkHuman share the human's field list: a value a file
  // may not write is refused in code too, under the file's key.
  const sim::DistanceField field(testing::freeGrid(4.0, 2.0, 0.1, {0.0, 0.0}));
  const HumanConfig h = testing::walker({1.0, 1.0}, {{3.0, 1.0}});
  HumanConfig bad = h;
  bad.radius = 0.01;  // below 0.05 m: Box2D's contacts are not reliable for so small a disc
  EXPECT_EQ(refusedKey(bad, field), "humans[2].radius");
  bad = h;
  bad.preferred_speed = 6.0;
  EXPECT_EQ(refusedKey(bad, field), "humans[2].speed");
  bad = h;
  bad.social.max_speed_factor = 0.5;  // could never walk its own preferred speed
  EXPECT_EQ(refusedKey(bad, field), "humans[2].reaction.max_speed_factor");
  bad = h;
  bad.social.wall_range = 0.0;
  EXPECT_EQ(refusedKey(bad, field), "humans[2].reaction.wall_range");
  bad = h;
  bad.start = {NAN, 1.0};
  EXPECT_EQ(refusedKey(bad, field), "humans[2].start");
  try {
    bad = h;
    bad.sight_range = -1.0;
    checkHuman(bad, 0, field);
    FAIL() << "no error";
  } catch (const sim::ConfigError& e) {
    EXPECT_STREQ(e.what(), "humans[0].reaction.sight_range: must be in (0, 100], got -1");
  }
}

}  // namespace
}  // namespace lookout::agents
