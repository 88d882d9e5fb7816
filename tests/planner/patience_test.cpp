// Patience (planner/band/patience.hpp): the relief by hand, and a robot that
// a standing person would hold for good getting by.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lookout/planner/band/patience.hpp"
#include "lookout/planner/band/teb_planner.hpp"
#include "teb_loop_fixture.hpp"

namespace lookout::planner {
namespace {

TEST(PatienceTest, ReliefGrowsAfterTheWaitAndEndsAtTheNextProgress) {
  // Defaults: after 10 s, progress 0.3 m, 0.05 m/s, at most 0.45 m.
  Patience patience;
  EXPECT_DOUBLE_EQ(patience.update(0.0, 20.0), 0.0);  // the reference: 20 m at t = 0
  EXPECT_DOUBLE_EQ(patience.update(5.0, 19.8), 0.0);  // 0.2 m is not progress, and 5 s < 10 s
  EXPECT_DOUBLE_EQ(patience.update(10.0, 19.8), 0.0);  // waited exactly `after`
  EXPECT_NEAR(patience.update(14.0, 19.75), 0.05 * 4.0, 1e-12);  // 4 s beyond: 0.2 m
  EXPECT_NEAR(patience.update(30.0, 19.75), 0.45, 1e-12);  // 20 s beyond: 1.0 m, capped at 0.45
  // 19.7 m: 0.3 m less than the reference, progress: relief 0, a new wait from t = 31.
  EXPECT_DOUBLE_EQ(patience.update(31.0, 19.7), 0.0);
  EXPECT_NEAR(patience.update(43.0, 19.7), 0.05 * 2.0, 1e-12);  // 12 s after 31: 2 s beyond
  // An earlier time is a new episode: the wait starts again.
  EXPECT_DOUBLE_EQ(patience.update(0.0, 19.7), 0.0);
  EXPECT_DOUBLE_EQ(patience.update(10.5, 19.7), 0.05 * 0.5);
}

TEST(PatienceTest, DisabledGivesNoRelief) {
  PatienceConfig config;
  config.enabled = false;
  Patience patience(config);
  patience.update(0.0, 5.0);
  EXPECT_DOUBLE_EQ(patience.update(100.0, 5.0), 0.0);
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
  // progress, her disc shrinks by 0.05 m a second up to 0.45 m, so the term
  // asks for 0.15 m and the robot gets by without touching (gap > 0).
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
