// The profile registry: the known names and the error for an unknown one.

#include "planner/profiles.hpp"

#include <gtest/gtest.h>

namespace lookout::planner {
namespace {

const sim::RobotDescription robot;  // the paper's PR2

TEST(ProfilesTest, SimpleIsKnownAndBuilt) {
  const std::vector<std::string> names = plannerProfileNames();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "simple");
  EXPECT_TRUE(isPlannerProfile("simple"));
  EXPECT_FALSE(isPlannerProfile("Simple"));

  PlannerParams params;  // profile "simple" by default
  const std::unique_ptr<LocalPlanner> planner = makeLocalPlanner(params, robot);
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->name(), "simple");
}

TEST(ProfilesTest, TheOptimizingProfilesAreKnownAndBuilt) {
  const std::vector<std::string> expected{"simple", "smb", "cohan", "cohan-invisible"};
  EXPECT_EQ(plannerProfileNames(), expected);
  for (const char* name : {"smb", "cohan", "cohan-invisible"}) {
    PlannerParams params;
    params.profile = name;
    const std::unique_ptr<LocalPlanner> planner = makeLocalPlanner(params, robot);
    ASSERT_NE(planner, nullptr);
    EXPECT_EQ(planner->name(), name);
  }
}

TEST(ProfilesTest, TheOptimizingProfilesGetTheTebParametersAndTheRobot) {
  // The robot's max_forward 0.3: far from the goal, after a few cycles from
  // 0.3 m/s, the command is at most 0.3 m/s.
  PlannerParams params;
  params.profile = "cohan";
  sim::RobotDescription slow;
  slow.limits.max_forward = 0.3;
  const std::unique_ptr<LocalPlanner> planner = makeLocalPlanner(params, slow);
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}};
  LocalPlannerInput input;
  input.global_path = &path;
  input.goal = {10.0, 0.0, 0.0};
  input.robot.twist = {0.3, 0.0};
  const LocalPlannerOutput out = planner->plan(input);
  EXPECT_TRUE(out.ok);
  EXPECT_LE(out.command.v, 0.3);
  EXPECT_GT(out.command.v, 0.25);
  params.teb.band.dt_ref = -1.0;
  EXPECT_THROW(makeLocalPlanner(params, robot), std::invalid_argument);
}

TEST(ProfilesTest, TheSimpleProfileGetsTheRobot) {
  // The robot's max_forward 0.3: on a straight path far from the goal the command is 0.3 m/s.
  PlannerParams params;
  sim::RobotDescription slow;
  slow.limits.max_forward = 0.3;
  const std::unique_ptr<LocalPlanner> planner = makeLocalPlanner(params, slow);
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}};
  LocalPlannerInput input;
  input.global_path = &path;
  EXPECT_DOUBLE_EQ(planner->plan(input).command.v, 0.3);
}

TEST(ProfilesTest, UnknownProfileThrowsNamingTheKnownOnes) {
  PlannerParams params;
  params.profile = "teb";
  try {
    makeLocalPlanner(params, robot);
    FAIL() << "no exception for an unknown profile";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'teb'"), std::string::npos) << message;
    for (const std::string& name : plannerProfileNames()) {
      EXPECT_NE(message.find(name), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace lookout::planner
