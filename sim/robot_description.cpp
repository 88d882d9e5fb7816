// The robot description's check: the radius, then the limits' field list.

#include "lookout/sim/robot_description.hpp"

#include <sstream>

#include "lookout/sim/config_error.hpp"
#include "lookout/sim/field_checks.hpp"

namespace lookout::sim {

void checkRobotDescription(const RobotDescription& robot) {
  if (!positive().contains(robot.radius)) {
    std::ostringstream got;
    got << robot.radius;
    throw ConfigError("robot.radius", positive().rule() + ", got " + got.str());
  }
  checkFields(diffDriveLimitsFields(), robot.limits, "robot.limits.");
}

}  // namespace lookout::sim
