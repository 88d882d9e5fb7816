#pragma once
// The robot as every layer that plans for it or senses from it sees it: its
// circular footprint and its base's limits. One description, handed to the
// planners when they are built, instead of a copy of the radius and the
// limits in each planner's configuration. A scenario's `robot:` block fills
// it (scenarios::RobotSpec::description()).

#include "lookout/sim/diff_drive.hpp"

namespace lookout::sim {

// Defaults are the paper's PR2 (see ../shared/DESIGN.md).
struct RobotDescription {
  double radius = 0.34;     // m, circular footprint
  DiffDriveLimits limits;   // speeds and accelerations
};

// Throws ConfigError naming "robot.radius" (finite and > 0) or the limit
// ("robot.limits.max_turn", the rules of diffDriveLimitsFields()). A scenario
// file's robot is checked by the reader first, with the file and line, so
// this reaches the user only from a program that built the description itself.
void checkRobotDescription(const RobotDescription& robot);

}  // namespace lookout::sim
