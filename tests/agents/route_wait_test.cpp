// Waiting at a waypoint for the time it says, ending a route, and looping.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "agents_fixture.hpp"

namespace lookout::agents {
namespace {

using testing::SmallWorld;

SmallWorld openWorld() { return SmallWorld(testing::freeGrid(30.0, 30.0, 0.1, {-15.0, -15.0})); }

constexpr double kDt = 0.01;  // the world's default step

TEST(RouteWait, WaitsTheWaypointsTimeThenGoesOn) {
  // (0, 0) -> (3, 0), wait 2 s -> (6, 0). Arrival is the step that first finds
  // the human within 0.1 m (wait_left set to 2); the wait then counts down by
  // 0.01 s per step, so it leaves 200 steps later: departure - arrival = 2 s.
  HumanConfig human = testing::walker({0.0, 0.0}, {{3.0, 0.0}, {6.0, 0.0}});
  human.route[0].wait_s = 2.0;
  SmallWorld w = openWorld();
  Crowd crowd({human}, w.world, w.field);
  double arrival = -1.0;
  double departure = -1.0;
  double drift = 0.0;  // furthest from (3, 0) during the wait's second half
  for (int k = 0; k < 1500; ++k) {
    const double t = w.world.time();
    step(w, crowd, testing::robotAt({-50.0, -50.0}));
    const HumanState& s = crowd.states()[0];
    if (arrival < 0.0 && s.wait_left > 0.0) arrival = t;
    if (departure < 0.0 && s.next_waypoint == 1) departure = t;
    if (arrival >= 0.0 && departure < 0.0 && t >= arrival + 1.0) {
      drift = std::max(drift, (s.position - Vec2(3.0, 0.0)).norm());
    }
  }
  ASSERT_GE(arrival, 0.0);
  ASSERT_GE(departure, 0.0);
  // 3 m at up to 1.3 m/s, braking into the stop: 2.3 s at the least.
  EXPECT_GT(arrival, 3.0 / 1.3);
  EXPECT_NEAR(departure - arrival, 2.0, kDt + 1e-9);
  // It holds its place while waiting (it came in braking, so it stands on the spot).
  EXPECT_LT(drift, 0.15);
  // It ends at (6, 0), finished and no longer active, and stays there.
  const HumanState& s = crowd.states()[0];
  EXPECT_TRUE(s.finished);
  EXPECT_FALSE(s.active);
  EXPECT_LT((s.position - Vec2(6.0, 0.0)).norm(), 0.15);
  EXPECT_LT(s.velocity.norm(), 0.02);
}

TEST(RouteWait, ALoopingRouteComesBackToItsFirstWaypoint) {
  // Start (0, 0); loop (4, 0) -> (4, 3) -> (0, 3) -> back to (4, 0). One lap
  // from (4, 0): 3 m up, 4 m left, 5 m on the diagonal back = 12 m, 9.2 s at
  // 1.3 m/s. Each corner costs some: it turns only on reaching the waypoint,
  // so it runs on by about v0 tau = 0.65 m while its velocity relaxes to the
  // new leg (about 0.5 s a corner, measured 10.8 to 11.0 s a lap).
  HumanConfig human = testing::walker({0.0, 0.0}, {{4.0, 0.0}, {4.0, 3.0}, {0.0, 3.0}});
  human.loop = true;
  SmallWorld w = openWorld();
  Crowd crowd({human}, w.world, w.field);
  std::vector<int> order;      // the waypoints headed for, as they change
  std::vector<double> back_at;  // times when waypoint 0 was left again
  int previous = 0;
  order.push_back(0);
  for (int k = 0; k < 3000; ++k) {
    const double t = w.world.time();
    step(w, crowd, testing::robotAt({-50.0, -50.0}));
    const HumanState& s = crowd.states()[0];
    ASSERT_TRUE(s.active);
    ASSERT_FALSE(s.finished);
    if (s.next_waypoint != previous) {
      order.push_back(s.next_waypoint);
      if (s.next_waypoint == 1) back_at.push_back(t);
      previous = s.next_waypoint;
    }
  }
  // 30 s: over three laps, each waypoint in turn.
  ASSERT_GE(order.size(), 9u);
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], static_cast<int>(i % 3));
  ASSERT_GE(back_at.size(), 3u);
  for (std::size_t i = 1; i < back_at.size(); ++i) {
    const double lap = back_at[i] - back_at[i - 1];
    EXPECT_GT(lap, 12.0 / (1.3 * 1.3));  // never above the 1.3 x speed cap
    EXPECT_LT(lap, 12.0 / 1.3 + 3 * 0.7);  // and no more than 0.7 s lost per corner
  }
}

TEST(RouteWait, AnEmptyRouteFinishesAtOnceAndStaysPut) {
  SmallWorld w = openWorld();
  Crowd crowd({testing::walker({1.0, 2.0}, {})}, w.world, w.field);
  for (int k = 0; k < 100; ++k) step(w, crowd, testing::robotAt({-50.0, -50.0}));
  const HumanState& s = crowd.states()[0];
  EXPECT_TRUE(s.started);
  EXPECT_TRUE(s.finished);
  EXPECT_FALSE(s.active);
  EXPECT_EQ(s.position, Vec2(1.0, 2.0));
}

}  // namespace
}  // namespace lookout::agents
