// Programmer errors (LOOKOUT_CHECK) and the robot description's check.

#include "lookout/sim/programmer_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lookout/sim/config_error.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::sim {
namespace {

int checkedHalf(int even) {
  LOOKOUT_CHECK(even % 2 == 0, "the count must be even, got " + std::to_string(even));
  return even / 2;
}

TEST(ProgrammerErrorTest, ACheckThatHoldsPassesAndOneThatFailsNamesFileLineAndCondition) {
  EXPECT_EQ(checkedHalf(4), 2);
  try {
    checkedHalf(3);
    FAIL() << "no exception for a failed check";
  } catch (const ProgrammerError& e) {
    const std::string message = e.what();
    EXPECT_EQ(e.file(), "sim/programmer_error_test.cpp");
    EXPECT_GT(e.line(), 0);
    EXPECT_EQ(message, "sim/programmer_error_test.cpp:" + std::to_string(e.line()) +
                           ": check failed: even % 2 == 0: the count must be even, got 3");
  }
}

TEST(ProgrammerErrorTest, IsALogicErrorNeverAnInputError) {
  // The command line turns InputError into exit code 2 and every other
  // exception into 1 ("internal error").
  try {
    checkedHalf(1);
  } catch (const InputError&) {
    FAIL() << "a programmer's error caught as bad input";
  } catch (const std::logic_error&) {
    SUCCEED();
  }
}

TEST(RobotDescriptionTest, ThePr2PassesAndABadRadiusOrLimitIsNamed) {
  EXPECT_NO_THROW(checkRobotDescription(RobotDescription{}));
  auto refusal = [](const RobotDescription& robot) -> std::string {
    try {
      checkRobotDescription(robot);
    } catch (const ConfigError& e) {
      return e.field();
    }
    return "accepted";
  };
  RobotDescription robot;
  robot.radius = std::nan("");
  EXPECT_EQ(refusal(robot), "robot.radius");
  robot.radius = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal(robot), "robot.radius");
  robot.radius = -0.3;
  EXPECT_EQ(refusal(robot), "robot.radius");
  robot = RobotDescription{};
  robot.limits.max_linear_accel = 0.0;
  EXPECT_EQ(refusal(robot), "robot.limits.max_linear_accel");
  robot = RobotDescription{};
  robot.limits.max_backward = 0.0;  // a base that cannot reverse
  EXPECT_EQ(refusal(robot), "accepted");
}

}  // namespace
}  // namespace lookout::sim
