// The profile registry: the known names and the error for an unknown one.

#include "planner/profiles.hpp"

#include <gtest/gtest.h>

namespace lookout::planner {
namespace {

TEST(ProfilesTest, SimpleIsKnownAndBuilt) {
  const std::vector<std::string> names = plannerProfileNames();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "simple");
  EXPECT_TRUE(isPlannerProfile("simple"));
  EXPECT_FALSE(isPlannerProfile("Simple"));

  PlannerParams params;  // profile "simple" by default
  const std::unique_ptr<LocalPlanner> planner = makeLocalPlanner(params);
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->name(), "simple");
}

TEST(ProfilesTest, TheProfileGetsItsParameters) {
  // max_forward 0.3: on a straight path far from the goal the command is 0.3 m/s.
  PlannerParams params;
  params.simple.max_forward = 0.3;
  const std::unique_ptr<LocalPlanner> planner = makeLocalPlanner(params);
  const std::vector<Vec2> path{{0.0, 0.0}, {10.0, 0.0}};
  LocalPlannerInput input;
  input.global_path = &path;
  EXPECT_DOUBLE_EQ(planner->plan(input).command.v, 0.3);
}

TEST(ProfilesTest, UnknownProfileThrowsNamingTheKnownOnes) {
  PlannerParams params;
  params.profile = "teb";
  try {
    makeLocalPlanner(params);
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
