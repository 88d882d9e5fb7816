// Two humans whose paths cross (head-on, at right angles, head-on in a
// corridor) never overlap and both reach their goals.

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/agents/triggers/at_time.hpp"
#include "agents_fixture.hpp"

namespace lookout::agents {
namespace {

using testing::SmallWorld;

struct CrossingResult {
  double closest = INFINITY;  // m, centre to centre, over every step
  bool clear_of_walls = true;
  int steps_to_finish = -1;   // the first step after which both have finished
};

CrossingResult run(SmallWorld& w, Crowd& crowd, int max_steps) {
  CrossingResult result;
  for (int k = 0; k < max_steps; ++k) {
    step(w, crowd, testing::robotAt({-50.0, -50.0}));
    const auto& s = crowd.states();
    result.closest = std::min(result.closest, (s[0].position - s[1].position).norm());
    result.clear_of_walls = result.clear_of_walls && testing::clearOfWalls(w, crowd);
    if (result.steps_to_finish < 0 && s[0].finished && s[1].finished) result.steps_to_finish = k;
  }
  return result;
}

// Both discs 0.3 m: they overlap below 0.6 m centre to centre; Box2D's contact
// slop is a few millimetres, so a touch would show as about 0.6 m.
constexpr double kTouching = 0.6;

SmallWorld openWorld() { return SmallWorld(testing::freeGrid(30.0, 30.0, 0.1, {-15.0, -15.0})); }

TEST(Crossing, HeadOnTheyPassWithoutTouching) {
  // (-5, 0) -> (5, 0) and back: 10 m at 1.3 m/s is 7.7 s alone; allow 15 s.
  SmallWorld w = openWorld();
  Crowd crowd({testing::walker({-5.0, 0.0}, {{5.0, 0.0}}), testing::walker({5.0, 0.0}, {{-5.0, 0.0}})},
              w.world, w.field);
  const CrossingResult r = run(w, crowd, 1500);
  EXPECT_GT(r.closest, kTouching + 0.05);
  EXPECT_EQ(w.world.contacts().human_human, 0);
  ASSERT_GE(r.steps_to_finish, 0);
  // Finished means within 0.1 m of the goal or having passed it close by.
  EXPECT_LT((crowd.states()[0].position - Vec2(5.0, 0.0)).norm(), 0.5);
  EXPECT_LT((crowd.states()[1].position - Vec2(-5.0, 0.0)).norm(), 0.5);
}

TEST(Crossing, AtRightAnglesTheyPassWithoutTouching) {
  // Both reach the crossing point (0, 0) at the same moment if neither gives way.
  SmallWorld w = openWorld();
  Crowd crowd({testing::walker({-5.0, 0.0}, {{5.0, 0.0}}), testing::walker({0.0, -5.0}, {{0.0, 5.0}})},
              w.world, w.field);
  const CrossingResult r = run(w, crowd, 1500);
  EXPECT_GT(r.closest, kTouching + 0.05);
  EXPECT_EQ(w.world.contacts().human_human, 0);
  ASSERT_GE(r.steps_to_finish, 0);
  EXPECT_LT((crowd.states()[0].position - Vec2(5.0, 0.0)).norm(), 0.5);
  EXPECT_LT((crowd.states()[1].position - Vec2(0.0, 5.0)).norm(), 0.5);
}

TEST(Crossing, HeadOnInACorridorNeitherTouchesTheOtherNorAWall) {
  // A corridor 2 m wide (walls at y in [-1.2, -1] and [1, 1.2]) and 14 m long.
  // Side by side the two discs need 1.2 m; the rest is the walls' margin.
  sim::OccupancyGrid grid = testing::freeGrid(16.0, 3.0, 0.05, {-8.0, -1.5});
  testing::fillBox(grid, {-8.0, -1.5}, {8.0, -1.0});
  testing::fillBox(grid, {-8.0, 1.0}, {8.0, 1.5});
  SmallWorld w(grid);
  Crowd crowd({testing::walker({-6.0, 0.0}, {{6.0, 0.0}}), testing::walker({6.0, 0.0}, {{-6.0, 0.0}})},
              w.world, w.field);
  const CrossingResult r = run(w, crowd, 2000);
  EXPECT_TRUE(r.clear_of_walls);
  EXPECT_GT(r.closest, kTouching + 0.05);
  EXPECT_EQ(w.world.contacts().human_human, 0);
  EXPECT_EQ(w.world.contacts().human_wall, 0);
  ASSERT_GE(r.steps_to_finish, 0);
  EXPECT_LT((crowd.states()[0].position - Vec2(6.0, 0.0)).norm(), 0.5);
  EXPECT_LT((crowd.states()[1].position - Vec2(-6.0, 0.0)).norm(), 0.5);
}

TEST(Crossing, AWalkerGoesRoundAHumanWhoHasNotStarted) {
  // The second human waits for t = 100 s, standing on the first one's path.
  // It stays a body: the walker passes it without touching.
  HumanConfig standing = testing::walker({0.0, 0.0}, {{0.0, 5.0}});
  standing.trigger = atTime(100.0);
  SmallWorld w = openWorld();
  Crowd crowd({testing::walker({-5.0, 0.0}, {{5.0, 0.0}}), standing}, w.world, w.field);
  const CrossingResult r = run(w, crowd, 1500);
  EXPECT_GT(r.closest, kTouching);
  EXPECT_TRUE(crowd.states()[0].finished);
  EXPECT_FALSE(crowd.states()[1].started);
}

TEST(Crossing, ReplaysBitForBit) {
  // Same configs, same calls: the same positions to the last bit.
  auto final_positions = [] {
    SmallWorld w = openWorld();
    Crowd crowd({testing::walker({-5.0, 0.0}, {{5.0, 0.0}}), testing::walker({0.0, -5.0}, {{0.0, 5.0}})},
                w.world, w.field);
    run(w, crowd, 700);
    return std::make_pair(crowd.states()[0].position, crowd.states()[1].position);
  };
  EXPECT_EQ(final_positions(), final_positions());
}

}  // namespace
}  // namespace lookout::agents
