// The band planners' pulling over (planner/band/band_pull_over.hpp): when it
// starts, what it commands, and when it ends. On the corridor of
// pull_over_test.cpp: a 12 m x 4 m grid of 0.05 m cells, free for
// 1 <= y < 3; the robot (the PR2, radius 0.34) at (6, 2) facing +x on the
// path (1, 2) -> (11, 2), the walls kept 0.34 + 0.05 = 0.39 m off.

#include "lookout/planner/band/band_pull_over.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "planner_test_maps.hpp"

namespace lookout::planner {
namespace {

constexpr double kClearance = 0.39;
constexpr double kPeriod = 0.1;

class BandPullOverTest : public ::testing::Test {
 protected:
  BandPullOverTest() : grid_(corridor()), field_(grid_) {}
  static sim::OccupancyGrid corridor() {
    sim::OccupancyGrid grid = testing::freeGrid(240, 80, 0.05);
    testing::occupy(grid, 0, 0, 239, 19);   // y < 1
    testing::occupy(grid, 0, 60, 239, 79);  // y >= 3
    return grid;
  }
  // The robot at rest at (6, 2) facing +x at `time`, a person at (x, 2)
  // walking at vx along x.
  LocalPlannerInput input(double time, double x, double vx) const {
    LocalPlannerInput in;
    in.time = time;
    in.robot.pose = Pose2{6.0, 2.0, 0.0};
    in.global_path = &path_;
    in.field = &field_;
    PlannedHuman person;
    person.id = 3;
    person.position = Vec2(x, 2.0);
    person.velocity = Vec2(vx, 0.0);
    in.humans = {person};
    return in;
  }
  static BandPullOverConfig on() {
    BandPullOverConfig config;
    config.enabled = true;
    return config;
  }
  sim::OccupancyGrid grid_;
  sim::DistanceField field_;
  std::vector<Vec2> path_{Vec2(1.0, 2.0), Vec2(11.0, 2.0)};
  sim::RobotDescription robot_;
};

// The spot for a person standing straight ahead at (6.9, 2): (5.4, 1.4)
// (pull_over_test.cpp). From the robot it is 0.6 sqrt 2 = 0.849 m away, 45
// degrees off its back: curvature 2 sin 45 / 0.849 = 1 / 0.6, full speed
// backwards (0.4 < sqrt(2 0.25 0.849)), w = 0.4 / 0.6 = 0.667 rad/s, under
// min(1.2, sqrt(2 0.4 pi/4) = 0.79). Braking from it, reached from rest in one
// 0.1 s period, keeps the walls 0.39 m off: the command is kept.
TEST_F(BandPullOverTest, ABandBackingAwayFromAPersonStandingAheadBacksToTheSpotAside) {
  BandPullOver pull(on());
  const std::optional<Twist> t = pull.update(input(10.0, 6.9, -0.1), Twist{-0.2, 0.0}, robot_, kClearance, kPeriod);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(t->v, -0.4, 1e-12);
  EXPECT_NEAR(t->w, 0.4 / 0.6, 1e-9);
  EXPECT_TRUE(pull.active());
  // Next cycle, whatever the band says (forwards now), still pulling over.
  EXPECT_TRUE(pull.update(input(10.1, 6.9, -0.1), Twist{0.3, 0.0}, robot_, kClearance, kPeriod).has_value());
  // She is past (x = 5.9, behind the robot along the path): the band again.
  EXPECT_FALSE(pull.update(input(10.2, 5.9, -0.1), Twist{0.3, 0.0}, robot_, kClearance, kPeriod).has_value());
  EXPECT_FALSE(pull.active());
}

TEST_F(BandPullOverTest, ItWaitsAtMostWaitSecondsAndEndsWhenSheIsOutOfSight) {
  BandPullOver pull(on());
  ASSERT_TRUE(pull.update(input(10.0, 6.9, -0.1), Twist{-0.2, 0.0}, robot_, kClearance, kPeriod).has_value());
  EXPECT_TRUE(pull.update(input(17.9, 6.9, -0.1), Twist{-0.2, 0.0}, robot_, kClearance, kPeriod).has_value());
  // 8 s after it began: over (and, the band still backing, it begins afresh
  // only on the next cycle's call).
  EXPECT_FALSE(pull.update(input(18.0, 6.9, -0.1), Twist{-0.2, 0.0}, robot_, kClearance, kPeriod).has_value());
  BandPullOver other(on());
  ASSERT_TRUE(other.update(input(10.0, 6.9, -0.1), Twist{-0.2, 0.0}, robot_, kClearance, kPeriod).has_value());
  LocalPlannerInput gone = input(10.1, 6.9, -0.1);
  gone.humans.clear();
  EXPECT_FALSE(other.update(gone, Twist{-0.2, 0.0}, robot_, kClearance, kPeriod).has_value());
}

TEST_F(BandPullOverTest, OnlyABandBackingAwayFromASlowPersonComingAtItStartsIt) {
  const auto starts = [&](const BandPullOverConfig& config, double x, double vx, double band_v) {
    BandPullOver pull(config);
    return pull.update(input(10.0, x, vx), Twist{band_v, 0.0}, robot_, kClearance, kPeriod).has_value();
  };
  EXPECT_TRUE(starts(on(), 6.9, -0.29, -0.06));
  EXPECT_FALSE(starts(on(), 6.9, -0.1, 0.3));     // the band drives on
  EXPECT_FALSE(starts(on(), 6.9, -0.1, -0.04));   // backs, but slower than trigger_speed 0.05
  EXPECT_FALSE(starts(on(), 6.9, -0.31, -0.2));   // she walks faster than holder_speed 0.3
  EXPECT_FALSE(starts(on(), 6.9, -0.04, -0.2));   // she comes at it slower than 0.05 m/s: stands
  EXPECT_FALSE(starts(on(), 6.9, 0.1, -0.2));     // she walks away
  EXPECT_FALSE(starts(on(), 8.1, -0.1, -0.2));    // 2.1 m away, beyond near (2 m)
  EXPECT_FALSE(starts(on(), 5.5, -0.1, -0.2));    // behind the robot
  BandPullOverConfig off = on();
  off.enabled = false;
  EXPECT_FALSE(starts(off, 6.9, -0.1, -0.2));  // off
}

}  // namespace
}  // namespace lookout::planner
