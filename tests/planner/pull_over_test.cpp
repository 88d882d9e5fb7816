// Pulling over (planner/pull_over.hpp), on a corridor worked by hand:
// a 12 m x 4 m grid of 0.05 m cells whose rows below y = 1 and from y = 3
// are wall, so the corridor is free for 1 <= y < 3 and a point's clearance
// there is min(y - 1, 3 - y). The robot (radius 0.34, clearance 0.34 + 0.05
// = 0.39) stands on its centre line at (6, 2) facing +x.

#include "lookout/planner/pull_over.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner_test_maps.hpp"

namespace lookout::planner {
namespace {

constexpr double kRadius = 0.34;
constexpr double kClearance = 0.39;
constexpr double kGap = 0.1;

class PullOverTest : public ::testing::Test {
 protected:
  PullOverTest() : grid_(corridor()), field_(grid_) {}
  static sim::OccupancyGrid corridor() {
    sim::OccupancyGrid grid = testing::freeGrid(240, 80, 0.05);
    testing::occupy(grid, 0, 0, 239, 19);   // y < 1
    testing::occupy(grid, 0, 60, 239, 79);  // y >= 3
    return grid;
  }
  std::optional<Vec2> spot(const Vec2& holder, const Vec2& moved, const std::vector<PlannedHuman>& humans = {}) const {
    return pullOverSpot(Pose2{6.0, 2.0, 0.0}, kRadius, holder, moved, kClearance, kGap, humans, field_);
  }
  sim::OccupancyGrid grid_;
  sim::DistanceField field_;
};

PlannedHuman personAt(double x, double y) {
  PlannedHuman h;
  h.id = 2;
  h.position = Vec2(x, y);
  h.radius = 0.3;
  return h;
}

TEST_F(PullOverTest, HeldByAPersonAheadItBacksToTheRightAsFarAsTheWallAllows) {
  // She stands at (6.9, 2.3), 0.3 m left of the robot's line: the spot is
  // (6 - a, 2 - a). Its clearance 1 - a must be at least 0.39, so a <= 0.61:
  // a = 0.60 of the 5 cm steps, the spot (5.4, 1.4), clearance 0.40. Its
  // chord's clearance falls from 1.0 to 0.40, above the floor 0.389; the spot
  // is 1.75 m from her, farther than the robot's 0.95 m.
  const std::optional<Vec2> s = spot(Vec2(6.9, 2.3), Vec2::Zero());
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->x(), 5.4, 1e-9);
  EXPECT_NEAR(s->y(), 1.4, 1e-9);
}

TEST_F(PullOverTest, OnlyTheRightAndOnlyAWayThatOpensTheGapFromTheStart) {
  // Straight ahead at (6.9, 2): away from her is (-1, 0), the way to the
  // right (-1, -1) / sqrt 2, 45 degrees off it: (5.4, 1.4) as above.
  std::optional<Vec2> s = spot(Vec2(6.9, 2.0), Vec2::Zero());
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->x(), 5.4, 1e-9);
  EXPECT_NEAR(s->y(), 1.4, 1e-9);
  // At (6.9, 1.7), 0.3 m right of its line: away from her is (-0.949,
  // 0.316), and the way to the right meets it at cos = 0.447, more than 60
  // degrees off (the gap to her would hardly open): no spot. The left is not
  // tried: it would only back the robot along her way.
  EXPECT_FALSE(spot(Vec2(6.9, 1.7), Vec2::Zero()).has_value());
  // The robot at (6, 1.6), clearance 0.6, her straight ahead: a spot
  // (6 - a, 1.6 - a) needs 0.6 - a >= 0.39, a <= 0.21, under the 0.3 m least.
  EXPECT_FALSE(pullOverSpot(Pose2{6.0, 1.6, 0.0}, kRadius, Vec2(6.9, 1.6), Vec2::Zero(), kClearance, kGap, {},
                            field_)
                   .has_value());
}

TEST_F(PullOverTest, APersonCrossingItsWayIsLetGoOnAndTheRobotPullsOverBehindThem) {
  // Straight ahead at (6.9, 2), having moved (0, -0.5): across the robot's
  // way, to its right. Towards the robot is (-0.9, 0) from her; the move has
  // no share along it (under cos 60 = 0.5 of it), so she is crossing, and the
  // robot pulls over to the side she leaves, the left: (5.4, 2.6), not
  // (5.4, 1.4) into where she goes.
  std::optional<Vec2> s = spot(Vec2(6.9, 2.0), Vec2(0.0, -0.5));
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->x(), 5.4, 1e-9);
  EXPECT_NEAR(s->y(), 2.6, 1e-9);
  // Crossing to the left, (0, 0.5): the right, (5.4, 1.4).
  s = spot(Vec2(6.9, 2.0), Vec2(0.0, 0.5));
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->y(), 1.4, 1e-9);
  // Coming at it instead, (-0.5, 0): the whole move is towards the robot,
  // not crossing: the right.
  s = spot(Vec2(6.9, 2.0), Vec2(-0.5, 0.0));
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->y(), 1.4, 1e-9);
  // A move under 0.1 m tells nothing: the right.
  s = spot(Vec2(6.9, 2.0), Vec2(0.0, -0.09));
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->y(), 1.4, 1e-9);
}

TEST_F(PullOverTest, SomeoneBehindShortensTheMoveOrLeavesNoSpot) {
  // A person at (5, 1.4) behind the robot, where it would go. The chord from
  // (6, 2) to (6 - a, 2 - a) comes nearest her at its end (her projection on
  // it, 1.13 m along, is past its a sqrt(2) <= 0.85 m): sqrt((1 - a)^2 +
  // (0.6 - a)^2) must be at least 0.34 + 0.3 + 0.1 = 0.74: a = 0.35 gives
  // 0.696, a = 0.30 gives 0.762: the spot (5.7, 1.7).
  const PlannedHuman holder = personAt(6.9, 2.3);
  std::optional<Vec2> s = spot(holder.position, Vec2::Zero(), {holder, personAt(5.0, 1.4)});
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->x(), 5.7, 1e-9);
  EXPECT_NEAR(s->y(), 1.7, 1e-9);
  // The holder herself, beyond the robot from every spot, is not in the way
  // (above). Someone at (5.65, 1.55), 0.07 m off the chords' line 0.57 m
  // along it (or 0.16 m from the ends of the shortest), leaves no spot.
  EXPECT_FALSE(spot(holder.position, Vec2::Zero(), {holder, personAt(5.65, 1.55)}).has_value());
}

TEST(PullOverCommandTest, ItBacksOnTheArcThroughTheSpotOrTurnsTowardsItFirst) {
  const sim::DiffDriveLimits pr2;  // 0.4 m/s backwards, 1.2 rad/s, 0.4 rad/s^2
  // Straight behind, 1 m: the back faces it; sqrt(2 0.25 1) = 0.71 does not
  // bind, so full speed backwards: (-0.4, 0).
  Twist t = pullOverCommand(Pose2{0.0, 0.0, 0.0}, Vec2(-1.0, 0.0), 0.4, 0.25, pr2, 2.0);
  EXPECT_DOUBLE_EQ(t.v, -0.4);
  EXPECT_DOUBLE_EQ(t.w, 0.0);
  // Behind and to the right, (-1, -1): 45 degrees anticlockwise of the back
  // (at 180 degrees, the spot at 225). The arc's curvature 2 sin 45 / sqrt 2
  // = 1, so w = 0.4 * 1, under min(1.2, sqrt(2 0.4 pi/4) = 0.79): (-0.4, 0.4).
  t = pullOverCommand(Pose2{0.0, 0.0, 0.0}, Vec2(-1.0, -1.0), 0.4, 0.25, pr2, 2.0);
  EXPECT_NEAR(t.v, -0.4, 1e-12);
  EXPECT_NEAR(t.w, 0.4, 1e-12);
  // Straight to the right, 90 degrees off the back: still backing, on the
  // arc of curvature 2 sin 90 / 1 = 2 (a quarter circle of radius 0.5): w =
  // 0.4 * 2 = 0.8, under min(1.2, sqrt(2 0.4 pi/2) = 1.121), so full speed.
  t = pullOverCommand(Pose2{0.0, 0.0, 0.0}, Vec2(0.0, -1.0), 0.4, 0.25, pr2, 2.0);
  EXPECT_NEAR(t.v, -0.4, 1e-12);
  EXPECT_NEAR(t.w, 0.8, 1e-12);
  // Ahead and to the right, (1, -1), 135 degrees off the back: turn on the
  // spot first, 2 * 3 pi/4 capped at sqrt(2 0.4 3 pi/4) = 1.373, and at
  // 1.2: anticlockwise (the back comes round from 180 towards 315 degrees).
  t = pullOverCommand(Pose2{0.0, 0.0, 0.0}, Vec2(1.0, -1.0), 0.4, 0.25, pr2, 2.0);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_DOUBLE_EQ(t.w, 1.2);
  // Within 5 cm: a stop.
  t = pullOverCommand(Pose2{0.0, 0.0, 0.0}, Vec2(-0.04, 0.0), 0.4, 0.25, pr2, 2.0);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_EQ(t.w, 0.0);
  // Near it, the goal ramp: 0.2 m away, sqrt(2 0.25 0.2) = 0.316 m/s.
  t = pullOverCommand(Pose2{0.0, 0.0, 0.0}, Vec2(-0.2, 0.0), 0.4, 0.25, pr2, 2.0);
  EXPECT_NEAR(t.v, -std::sqrt(0.1), 1e-12);
}

}  // namespace
}  // namespace lookout::planner
