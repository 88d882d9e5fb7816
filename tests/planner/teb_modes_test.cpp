// Mode switching: Pass Through on a passage, held 3 s after the last one;
// Approaching Goal within 1 m of the goal; Pass Through wins when both apply.

#include "planner/band/planner_modes.hpp"

#include <gtest/gtest.h>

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
