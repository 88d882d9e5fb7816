// The profile registry: the built-ins, the error for an unknown name, and a
// host program's own planner registered and built by name.

#include "lookout/planner/profiles.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "lookout/sim/programmer_error.hpp"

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
  // The built-ins come first (a test may have registered more after them).
  const std::vector<std::string> expected{"simple", "smb", "cohan", "cohan-invisible"};
  std::vector<std::string> names = plannerProfileNames();
  ASSERT_GE(names.size(), expected.size());
  names.resize(expected.size());
  EXPECT_EQ(names, expected);
  for (const PlannerProfile& profile : plannerProfiles()) {
    EXPECT_FALSE(profile.description.empty()) << profile.name;
    EXPECT_EQ(profile.description.find('\n'), std::string::npos) << profile.name;
  }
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

// A host program's planner: straight ahead at half the robot's top speed.
class HalfSpeedAhead : public LocalPlanner {
 public:
  explicit HalfSpeedAhead(const sim::RobotDescription& robot) : robot_(robot) {}
  LocalPlannerOutput plan(const LocalPlannerInput&) override {
    LocalPlannerOutput out;
    out.command = {0.5 * robot_.limits.max_forward, 0.0};
    return out;
  }
  std::string name() const override { return "half-speed-ahead"; }

 private:
  sim::RobotDescription robot_;
};

TEST(ProfilesTest, AHostProgramsPlannerIsRegisteredAndBuiltByName) {
  registerPlannerProfile("half-speed-ahead", "straight ahead at half the robot's top speed",
                         [](const PlannerParams&, const sim::RobotDescription& r) -> std::unique_ptr<LocalPlanner> {
                           return std::make_unique<HalfSpeedAhead>(r);
                         });
  EXPECT_TRUE(isPlannerProfile("half-speed-ahead"));
  const std::vector<std::string> names = plannerProfileNames();
  EXPECT_EQ(names.back(), "half-speed-ahead");  // after the built-ins
  EXPECT_NE(unknownPlannerProfileRule("x").find("half-speed-ahead"), std::string::npos);

  PlannerParams params;
  params.profile = "half-speed-ahead";
  sim::RobotDescription robot;
  robot.limits.max_forward = 0.6;
  const std::unique_ptr<LocalPlanner> planner = makeLocalPlanner(params, robot);
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->name(), "half-speed-ahead");
  EXPECT_DOUBLE_EQ(planner->plan(LocalPlannerInput{}).command.v, 0.3);  // it was given the robot

  // A second profile of a known name, built-in or registered, is refused.
  const PlannerFactory any = [](const PlannerParams&, const sim::RobotDescription& r) -> std::unique_ptr<LocalPlanner> {
    return std::make_unique<HalfSpeedAhead>(r);
  };
  EXPECT_THROW(registerPlannerProfile("half-speed-ahead", "again", any), sim::ProgrammerError);
  EXPECT_THROW(registerPlannerProfile("cohan", "a second cohan", any), sim::ProgrammerError);
  EXPECT_THROW(registerPlannerProfile("", "no name", any), sim::ProgrammerError);
  EXPECT_THROW(registerPlannerProfile("two-lines", "one\ntwo", any), sim::ProgrammerError);
  EXPECT_THROW(registerPlannerProfile("no-factory", "nothing to build", nullptr), sim::ProgrammerError);
  EXPECT_FALSE(isPlannerProfile("no-factory"));
  const std::vector<std::string> after = plannerProfileNames();
  EXPECT_EQ(std::count(after.begin(), after.end(), "cohan"), 1);
  EXPECT_EQ(after.size(), names.size());
}

}  // namespace
}  // namespace lookout::planner
