// The social force terms on configurations worked out by hand.

#include "lookout/agents/social_force.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "agents_fixture.hpp"

namespace lookout::agents {
namespace {

TEST(SocialForce, DrivingTermRelaxesTowardsTheDesiredVelocity) {
  // ((1.3, 0) - (0.3, 0.5)) / 0.5 = (2, -1).
  const Vec2 f = drivingForce({1.3, 0.0}, {0.3, 0.5}, 0.5);
  EXPECT_NEAR(f.x(), 2.0, 1e-12);
  EXPECT_NEAR(f.y(), -1.0, 1e-12);
}

TEST(SocialForce, AnisotropyWeighsAheadOneAndBehindLambda) {
  // lambda + (1 - lambda)(1 + cos phi) / 2 with lambda = 0.5.
  EXPECT_DOUBLE_EQ(anisotropicWeight(0.5, {1, 0}, {3, 0}), 1.0);    // phi = 0
  EXPECT_DOUBLE_EQ(anisotropicWeight(0.5, {1, 0}, {-2, 0}), 0.5);   // phi = 180
  EXPECT_DOUBLE_EQ(anisotropicWeight(0.5, {1, 0}, {0, 4}), 0.75);   // phi = 90
  EXPECT_NEAR(anisotropicWeight(0.2, {0, 2}, {1, 1}), 0.2 + 0.8 * (1 + std::sqrt(0.5)) / 2, 1e-12);
}

TEST(SocialForce, EllipseSemiMinorShrinksWhenClosingIn) {
  // Self at 0, other at (3, 0): d = self - other = (-3, 0). Walking at each
  // other at 1.3 m/s, step_time 1 s: y = (v_other - v_self) = (-2.6, 0).
  // |d| = 3, |d - y| = |(-0.4, 0)| = 0.4, 2b = sqrt(3.4^2 - 2.6^2) = sqrt(4.8).
  EXPECT_NEAR(ellipseSemiMinor({-3.0, 0.0}, {-2.6, 0.0}), 0.5 * std::sqrt(4.8), 1e-12);
  // No relative motion: b = |d|.
  EXPECT_NEAR(ellipseSemiMinor({-3.0, 4.0}, {0.0, 0.0}), 5.0, 1e-12);
  // Walking apart (y = (2.6, 0)): |d - y| = 5.6, 2b = sqrt(8.6^2 - 2.6^2) = sqrt(67.2) > 2 |d|.
  EXPECT_NEAR(ellipseSemiMinor({-3.0, 0.0}, {2.6, 0.0}), 0.5 * std::sqrt(67.2), 1e-12);
}

TEST(SocialForce, DiscRepulsionHasHelbingsMagnitudeAndPassesOnTheRight) {
  SocialForceParams p;  // A, B given below; lambda 0.5, evasion 0.5
  p.step_time = 0.0;    // circular: b = centre distance
  // Self at (0, 0) heading +x, other at (1, 0), both 0.3 m, at rest:
  // 2.1 exp((0.6 - 1) / 0.3) = 2.1 exp(-4/3) = 0.553554 ahead (w = 1), along
  // -x; the evasion share 0.5 x that to the right of +x, i.e. along -y.
  const Vec2 f = discRepulsion({{0, 0}, 0.3, {0, 0}}, {1, 0}, {{1, 0}, 0.3, {0, 0}}, 2.1, 0.3, p);
  EXPECT_NEAR(f.x(), -0.553554, 1e-6);
  EXPECT_NEAR(f.y(), -0.276777, 1e-6);
  // The same other behind (at (-1, 0)): weight lambda = 0.5, pushing +x, and
  // to the right of -x is +y.
  const Vec2 g = discRepulsion({{0, 0}, 0.3, {0, 0}}, {1, 0}, {{-1, 0}, 0.3, {0, 0}}, 2.1, 0.3, p);
  EXPECT_NEAR(g.x(), 0.276777, 1e-6);
  EXPECT_NEAR(g.y(), 0.138388, 1e-6);
  // Closing in head-on at 1.3 m/s each, 3 m apart, step_time 1 s: b = 1.095445
  // (above), 2.1 exp((0.6 - 1.095445) / 0.3) = 2.1 exp(-1.651484) = 0.402707.
  p.step_time = 1.0;
  const Vec2 h = discRepulsion({{0, 0}, 0.3, {1.3, 0}}, {1, 0}, {{3, 0}, 0.3, {-1.3, 0}}, 2.1, 0.3, p);
  EXPECT_NEAR(h.x(), -2.1 * std::exp((0.6 - 0.5 * std::sqrt(4.8)) / 0.3), 1e-9);
  EXPECT_NEAR(h.x(), -0.402707, 1e-6);
}

TEST(SocialForce, WallRepulsionFromTheDistanceField) {
  // A wall column at x in [2, 2.1) on a 10 cm grid; a 0.3 m human at
  // (1.5, 1.05) is 0.5 m from its face: 25 exp((0.3 - 0.5) / 0.08) =
  // 25 exp(-2.5) = 2.052125 m/s^2, along -x.
  sim::OccupancyGrid grid = testing::freeGrid(4.0, 2.0, 0.1, {0.0, 0.0});
  testing::fillBox(grid, {2.0, 0.0}, {2.1, 2.0});
  const sim::DistanceField field(grid);
  const Vec2 f = wallRepulsion(field, {1.5, 1.05}, 0.3, 25.0, 0.08);
  EXPECT_NEAR(f.x(), -2.052125, 1e-5);
  EXPECT_NEAR(f.y(), 0.0, 1e-9);
  // Beyond the grid there are no walls.
  EXPECT_EQ(wallRepulsion(field, {-1.0, 1.0}, 0.3, 25.0, 0.08), Vec2::Zero());
  // Nor in a grid without obstacles.
  const sim::DistanceField open(testing::freeGrid(4.0, 2.0, 0.1, {0.0, 0.0}));
  EXPECT_EQ(wallRepulsion(open, {1.5, 1.05}, 0.3, 25.0, 0.08), Vec2::Zero());
}

}  // namespace
}  // namespace lookout::agents
