// Mode switching: Pass Through on a passage, held 3 s after the last one;
// Approaching Goal within 1 m of the goal; Pass Through wins when both apply.

#include "lookout/planner/band/planner_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lookout::planner {
namespace {

using perception::PassageKind;

TEST(ModeSwitcherTest, NormalWithoutPassageFarFromTheGoal) {
  ModeSwitcher modes;
  EXPECT_EQ(modes.update(0.0, PassageKind::None, 5.0), PlannerMode::Normal);
  EXPECT_STREQ(plannerModeName(PlannerMode::Normal), "normal");
}

TEST(ModeSwitcherTest, APassageSwitchesToPassThroughHeldThreeSeconds) {
  // Door seen at t = 1.0 and 1.5: held through 1.5 + 3 = 4.5 s, normal after.
  ModeSwitcher modes;
  EXPECT_EQ(modes.update(1.0, PassageKind::Door, 5.0), PlannerMode::PassThrough);
  EXPECT_EQ(modes.update(1.5, PassageKind::Wall, 5.0), PlannerMode::PassThrough);
  EXPECT_EQ(modes.update(4.4, PassageKind::None, 5.0), PlannerMode::PassThrough);
  EXPECT_EQ(modes.update(4.5, PassageKind::None, 5.0), PlannerMode::PassThrough);
  EXPECT_EQ(modes.update(4.6, PassageKind::None, 5.0), PlannerMode::Normal);
  EXPECT_STREQ(plannerModeName(PlannerMode::PassThrough), "pass_through");
}

TEST(ModeSwitcherTest, PillarCountsAsAPassage) {
  ModeSwitcher modes;
  EXPECT_EQ(modes.update(0.0, PassageKind::Pillar, 5.0), PlannerMode::PassThrough);
}

TEST(ModeSwitcherTest, WithinOneMetreOfTheGoalIsApproachingGoal) {
  ModeSwitcher modes;
  EXPECT_EQ(modes.update(0.0, PassageKind::None, 1.01), PlannerMode::Normal);
  EXPECT_EQ(modes.update(0.1, PassageKind::None, 0.99), PlannerMode::ApproachingGoal);
  EXPECT_STREQ(plannerModeName(PlannerMode::ApproachingGoal), "approaching_goal");
}

TEST(ModeSwitcherTest, PassThroughWinsNearTheGoal) {
  ModeSwitcher modes;
  EXPECT_EQ(modes.update(0.0, PassageKind::Door, 0.5), PlannerMode::PassThrough);
  EXPECT_EQ(modes.update(3.5, PassageKind::None, 0.5), PlannerMode::ApproachingGoal);
}

TEST(ModeSwitcherTest, TheHoldLengthIsAParameter) {
  ModeConfig config;
  config.hold_time = 1.0;
  ModeSwitcher modes(config);
  modes.update(0.0, PassageKind::Door, 5.0);
  EXPECT_EQ(modes.update(1.0, PassageKind::None, 5.0), PlannerMode::PassThrough);
  EXPECT_EQ(modes.update(1.1, PassageKind::None, 5.0), PlannerMode::Normal);
}

TEST(ModeSwitcherTest, TimeGoingBackStartsAfresh) {
  // A new episode with the same planner object: the old detection is forgotten.
  ModeSwitcher modes;
  modes.update(10.0, PassageKind::Door, 5.0);
  EXPECT_EQ(modes.update(0.0, PassageKind::None, 5.0), PlannerMode::Normal);
}

}  // namespace
}  // namespace lookout::planner

namespace lookout::planner {
namespace {

TEST(LimitsInModeTest, PassThroughCapsTheForwardSpeedOnly) {
  // The robot: 0.7 m/s forward, 0.4 m/s backward; the cap 0.3 m/s. In Pass
  // Through forward is min(0.7, 0.3) = 0.3 and backward stays 0.4: a robot
  // backing away from a person who comes through the door is not slowed.
  sim::DiffDriveLimits robot;
  ModeConfig modes;
  const sim::DiffDriveLimits pass = limitsInMode(PlannerMode::PassThrough, robot, modes);
  EXPECT_DOUBLE_EQ(pass.max_forward, 0.3);
  EXPECT_DOUBLE_EQ(pass.max_backward, 0.4);
  EXPECT_DOUBLE_EQ(pass.max_turn, robot.max_turn);
  EXPECT_DOUBLE_EQ(pass.max_linear_accel, robot.max_linear_accel);
  // A cap above the robot's own limit changes nothing; other modes nothing.
  modes.pass_through_speed = 1.0;
  EXPECT_DOUBLE_EQ(limitsInMode(PlannerMode::PassThrough, robot, modes).max_forward, 0.7);
  EXPECT_DOUBLE_EQ(limitsInMode(PlannerMode::Normal, robot, {}).max_forward, 0.7);
  EXPECT_DOUBLE_EQ(limitsInMode(PlannerMode::ApproachingGoal, robot, {}).max_forward, 0.7);
}

}  // namespace
}  // namespace lookout::planner

namespace lookout::planner {
namespace {

TEST(PassThroughSpeedTest, FlatByDefaultAndOnABrakingCurveBeyondTheDistance) {
  ModeConfig modes;  // the paper: 0.3 m/s at any distance
  EXPECT_DOUBLE_EQ(passThroughSpeed(modes, 0.5), 0.3);
  EXPECT_DOUBLE_EQ(passThroughSpeed(modes, 50.0), 0.3);
  // Held to 0.3 m/s within 1 m; at 1.5 m sqrt(0.3^2 + 2 * 0.3 * 0.5) =
  // sqrt(0.39) = 0.6245 m/s; at 2.4 m sqrt(0.09 + 0.84) = sqrt(0.93).
  modes.pass_through_distance = 1.0;
  EXPECT_DOUBLE_EQ(passThroughSpeed(modes, 0.2), 0.3);
  EXPECT_DOUBLE_EQ(passThroughSpeed(modes, 1.0), 0.3);
  EXPECT_NEAR(passThroughSpeed(modes, 1.5), std::sqrt(0.39), 1e-12);
  EXPECT_NEAR(passThroughSpeed(modes, 2.4), std::sqrt(0.93), 1e-12);
  // The cap never lifts the robot's own limit: 0.964 > 0.7.
  EXPECT_DOUBLE_EQ(limitsInMode(PlannerMode::PassThrough, {}, modes, 2.4).max_forward, 0.7);
  EXPECT_NEAR(limitsInMode(PlannerMode::PassThrough, {}, modes, 1.5).max_forward, std::sqrt(0.39), 1e-12);
}

TEST(PassThroughSpeedTest, TheSwitcherRemembersThePassagesInvisibleHumansThroughTheHold) {
  // A door at t = 0 between invisible humans at (3, 1) and (3, -1); the
  // robot at the origin is sqrt(10) = 3.162 m from both. At t = 2 nothing is
  // detected (held): the distance is still to the door's humans, now from
  // (2, 0): sqrt(2).
  ModeSwitcher modes;
  EXPECT_TRUE(std::isinf(modes.passageDistance({0.0, 0.0})));
  perception::Passage door;
  door.kind = perception::PassageKind::Door;
  door.humans = {0, 1};
  std::vector<perception::InvisibleHuman> humans(2);
  humans[0].position = {3.0, 1.0};
  humans[1].position = {3.0, -1.0};
  EXPECT_EQ(modes.update(0.0, door, humans, 10.0), PlannerMode::PassThrough);
  EXPECT_NEAR(modes.passageDistance({0.0, 0.0}), std::sqrt(10.0), 1e-12);
  EXPECT_EQ(modes.update(2.0, perception::Passage{}, {}, 10.0), PlannerMode::PassThrough);
  EXPECT_NEAR(modes.passageDistance({2.0, 0.0}), std::sqrt(2.0), 1e-12);
  // A time earlier than the last is a new episode: the door is forgotten.
  EXPECT_EQ(modes.update(0.0, perception::Passage{}, {}, 10.0), PlannerMode::Normal);
  EXPECT_TRUE(std::isinf(modes.passageDistance({2.0, 0.0})));
}

}  // namespace
}  // namespace lookout::planner
