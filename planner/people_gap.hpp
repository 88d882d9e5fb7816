#pragma once
// The people's side of the admissible speed: how near the robot comes to the
// people it sees while it brakes. The band planner lowers its command's speed
// until braking from it comes no nearer anyone than braking at once does, or
// stays a margin clear (band: fallback.people_margin), so that the robot does
// not drive itself into a person the band's soft terms let it graze.

#include <vector>

#include "lookout/planner/local_planner.hpp"
#include "lookout/sim/diff_drive.hpp"

namespace lookout::planner {

// The least surface-to-surface gap between the robot's disc (radius) and the
// humans' over `command` reached from `twist` within the limits, held for
// `period`, then braked to rest at max_linear_accel with its turn rate kept
// (integrated every 0.02 s, as brakingKeepsClear), each human walking on at
// their velocity for `prediction` seconds and standing after. Infinity with
// no human (or none with a finite position); humans with a non-finite
// velocity stand.
double brakingGapToPeople(const Pose2& pose, const Twist& twist, const Twist& command,
                          const sim::DiffDriveLimits& limits, double period, double radius,
                          const std::vector<PlannedHuman>& humans, double prediction);

// The command's speed, lowered (admissibleSpeedBy) until braking from it
// keeps a gap of at least min(margin, the gap of braking at once, command
// speed 0 with its turn rate).
double peopleAdmissibleSpeed(const Pose2& pose, const Twist& twist, const Twist& command,
                             const sim::DiffDriveLimits& limits, double period, double radius,
                             const std::vector<PlannedHuman>& humans, double prediction, double margin);

}  // namespace lookout::planner
