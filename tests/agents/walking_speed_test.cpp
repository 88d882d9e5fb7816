// In open space a human walks its route at about its preferred speed.

#include <gtest/gtest.h>

#include "agents_fixture.hpp"

namespace lookout::agents {
namespace {

TEST(WalkingSpeed, AStraightTenMetreLegTakesAboutTenOverOnePointThreeSeconds) {
  // Route (0, 0) -> (2, 0) -> (12, 0) -> (14, 0), no waits: the 2 m run-up
  // takes the start's acceleration (v = 1.3 (1 - exp(-t / 0.5)), 98 % of 1.3
  // after 2 s), then the leg from x = 2 to x = 12 is timed. At 1.3 m/s it
  // takes 10 / 1.3 = 7.69 s; within 5 % of the speed is 1.235 to 1.365 m/s.
  testing::SmallWorld w(testing::freeGrid(20.0, 6.0, 0.1, {-3.0, -3.0}));
  Crowd crowd({testing::walker({0.0, 0.0}, {{2.0, 0.0}, {12.0, 0.0}, {14.0, 0.0}})}, w.world, w.field);
  double at_2 = -1.0;
  double at_12 = -1.0;
  for (int k = 0; k < 2000 && at_12 < 0.0; ++k) {
    step(w, crowd, testing::robotAt({-50.0, -50.0}));
    const double x = crowd.states()[0].position.x();
    if (at_2 < 0.0 && x >= 2.0) at_2 = w.world.time();
    if (at_12 < 0.0 && x >= 12.0) at_12 = w.world.time();
    EXPECT_NEAR(crowd.states()[0].position.y(), 0.0, 1e-6);  // straight
  }
  ASSERT_GE(at_2, 0.0);
  ASSERT_GE(at_12, 0.0);
  const double speed = 10.0 / (at_12 - at_2);
  EXPECT_NEAR(speed, 1.3, 0.05 * 1.3);
}

TEST(WalkingSpeed, APreferredSpeedOfZeroStandsStill) {
  // Speed 0: the cap 1.3 x 0 holds it on its start though it has a route.
  HumanConfig human = testing::walker({0.0, 0.0}, {{5.0, 0.0}});
  human.preferred_speed = 0.0;
  testing::SmallWorld w(testing::freeGrid(20.0, 6.0, 0.1, {-3.0, -3.0}));
  Crowd crowd({human}, w.world, w.field);
  for (int k = 0; k < 200; ++k) step(w, crowd, testing::robotAt({-50.0, -50.0}));
  EXPECT_EQ(crowd.states()[0].position, Vec2(0.0, 0.0));
  EXPECT_TRUE(crowd.states()[0].active);
}

}  // namespace
}  // namespace lookout::agents
