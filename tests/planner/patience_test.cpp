// Patience (planner/band/patience.hpp): the steps by hand, and a robot that
// a standing person would hold for good getting by.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lookout/planner/band/patience.hpp"
#include "lookout/planner/band/teb_planner.hpp"
#include "teb_loop_fixture.hpp"

namespace lookout::planner {
namespace {

TEST(PatienceTest, BackingAwayThenReliefAfterTheWaitBothEndAtTheNextProgress) {
  // Defaults: after 10 s, progress 0.3 m, then 3 s backing away, then
  // 0.05 m/s of relief, at most 0.45 m.
  Patience patience;
  PatienceStep step = patience.update(0.0, 20.0);  // the reference: 20 m at t = 0
  EXPECT_FALSE(step.retreat);
  EXPECT_DOUBLE_EQ(step.relief, 0.0);
  EXPECT_FALSE(patience.update(5.0, 19.8).retreat);   // 0.2 m is not progress, and 5 s < 10 s
  EXPECT_FALSE(patience.update(10.0, 19.8).retreat);  // waited exactly `after`
  step = patience.update(11.0, 19.9);                 // 1 s beyond: backing away (19.9 m: it went back)
  EXPECT_TRUE(step.retreat);
  EXPECT_DOUBLE_EQ(step.relief, 0.0);
  EXPECT_TRUE(patience.update(12.5, 20.4).retreat);  // 2.5 s beyond: still backing away
  step = patience.update(17.0, 20.4);                // 7 s beyond: 4 s of relief at 0.05 m/s
  EXPECT_FALSE(step.retreat);
  EXPECT_NEAR(step.relief, 0.2, 1e-12);
  // Backing away again every 13 s: 13 + 10 < t < 26, here t = 24, with
  // the relief growing on: 24 - 10 - 3 = 11 s of it, 0.55 capped at 0.45.
  step = patience.update(24.0, 20.4);
  EXPECT_TRUE(step.retreat);
  EXPECT_NEAR(step.relief, 0.45, 1e-12);
  EXPECT_FALSE(patience.update(27.0, 20.4).retreat);  // 27 mod 13 = 1: waiting again
  EXPECT_NEAR(patience.update(40.0, 19.75).relief, 0.45, 1e-12);  // 27 s of relief: 1.35 m, capped
  // 19.7 m: 0.3 m less than the reference, progress: a new wait from t = 41,
  // the 0.45 m relief fading at 0.05 m/s: 0.45 - 0.05 * 4 = 0.25 at t = 45,
  // gone by t = 50.
  step = patience.update(41.0, 19.7);
  EXPECT_FALSE(step.retreat);
  EXPECT_NEAR(step.relief, 0.45, 1e-12);
  EXPECT_NEAR(patience.update(45.0, 19.7).relief, 0.25, 1e-12);
  step = patience.update(52.0, 19.7);  // 1 s beyond the new wait: backing away, nothing carried
  EXPECT_TRUE(step.retreat);
  EXPECT_DOUBLE_EQ(step.relief, 0.0);
  EXPECT_NEAR(patience.update(56.0, 19.7).relief, 0.1, 1e-12);  // 5 s beyond: 2 s of relief
  // An earlier time is a new episode: the wait starts again.
  EXPECT_FALSE(patience.update(0.0, 19.7).retreat);
  EXPECT_FALSE(patience.update(10.0, 19.7).retreat);
}

TEST(PatienceTest, DisabledGivesNoRelief) {
  PatienceConfig config;
  config.enabled = false;
  Patience patience(config);
  patience.update(0.0, 5.0);
  EXPECT_FALSE(patience.update(11.0, 5.0).retreat);
  EXPECT_DOUBLE_EQ(patience.update(100.0, 5.0).relief, 0.0);
}

TEST(PatienceTest, RemainingIsThePathLeftFromTheRobotsProjection) {
  // An L: (0,0) -> (4,0) -> (4,3), 7 m. The robot at (2, 0.5) projects onto
  // (2, 0): 5 m left; beyond the end, 0.
  const std::vector<Vec2> path{{0.0, 0.0}, {4.0, 0.0}, {4.0, 3.0}};
  EXPECT_NEAR(remainingAlong(path, {2.0, 0.5}), 5.0, 1e-12);
  EXPECT_NEAR(remainingAlong(path, {4.5, 4.0}), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(remainingAlong({}, {0.0, 0.0}), 0.0);
}

TEST(PatienceTest, APersonStandingInANarrowCorridorNoLongerHoldsTheRobot) {
  // A corridor y in [1.8, 3.4] (walls below 1.8 and above 3.4, 1.6 m wide),
  // the path along its middle y = 2.6, from x = 1 to 9. A person (r = 0.3)
  // stands at (5, 3.05), 0.05 m from the upper wall's face. Beside her the
  // robot's centre keeps y >= 1.8 + 0.34 + 0.1 = 2.24 (the obstacle term's
  // 0.1 m): 0.81 m from her centre, a surface gap of 0.81 - 0.64 = 0.17 m,
  // far less than the 0.6 m the safety term keeps. Without patience the
  // robot waits before her to the time limit; with it, after 10 s without
  // progress it backs away for 3 s, then her disc shrinks by 0.05 m a second
  // up to 0.45 m, so the term asks for 0.15 m and the robot gets by without
  // touching (gap > 0).
  const sim::DistanceField field(
      testing::boxWorld(10.0, 5.0, {{0.0, 0.0, 10.0, 1.8}, {0.0, 3.4, 10.0, 5.0}}));
  testing::LoopSetup setup;
  setup.start = {1.0, 2.6, 0.0};
  setup.goal = {9.0, 2.6};
  setup.path = testing::straightPath({1.0, 2.7}, {9.0, 2.6});
  setup.field = &field;
  setup.time_limit = 70.0;
  PlannedHuman person;
  person.id = 0;
  person.position = {5.0, 3.05};
  setup.humans.push_back(person);

  TebConfig impatient;
  impatient.patience.enabled = false;
  TebPlanner waiting(impatient, tebProfile("cohan"), testing::kPr2);
  const testing::LoopResult held = runClosedLoop(waiting, setup);
  EXPECT_TRUE(std::isnan(held.arrival_time)) << "arrived at " << held.arrival_time << " s without patience";

  TebPlanner patient(TebConfig{}, tebProfile("cohan"), testing::kPr2);
  const testing::LoopResult result = runClosedLoop(patient, setup);
  ASSERT_FALSE(std::isnan(result.arrival_time)) << "held for good";
  EXPECT_GT(result.arrival_time, 10.0);  // not before the wait
  double gap = 1e9;
  for (const auto& s : result.samples) gap = std::min(gap, (s.pose.position() - person.position).norm() - 0.64);
  EXPECT_GT(gap, 0.0);
}

}  // namespace
}  // namespace lookout::planner
