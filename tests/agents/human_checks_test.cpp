// A human the model cannot use is refused with the key that is wrong.

#include "agents/human_checks.hpp"

#include <gtest/gtest.h>

#include "agents_fixture.hpp"
#include "sim/input_error.hpp"

namespace lookout::agents {
namespace {

// The key of the InputError that checkHuman throws, "" when it accepts.
std::string refusedKey(const HumanConfig& human, const sim::DistanceField& field) {
  try {
    checkHuman(human, 2, field);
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
  EXPECT_EQ(refusedKey(bad, field), "humans[2].reaction.field_of_view");
}

}  // namespace
}  // namespace lookout::agents
