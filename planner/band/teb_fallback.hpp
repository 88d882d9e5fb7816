#pragma once
// What the band planner sends when a solve fails: the last good plan moved on
// by the time since it was made, or, when there is none young enough, a stop
// that decelerates within the acceleration limits. Never a NaN.

#include <optional>
#include <vector>

#include "lookout/planner/local_planner.hpp"
#include "lookout/sim/diff_drive.hpp"
#include "lookout/sim/distance_field.hpp"

namespace lookout::planner {

// A good plan kept for the fallback: its poses and the twist on each interval.
struct StoredPlan {
  double time = 0.0;  // s, episode time it was planned at
  TimedTrajectory trajectory;
  std::vector<Twist> twists;  // twists[k] on trajectory[k] .. trajectory[k + 1]
};

// The stored plan `elapsed` seconds on: the twist of the interval under way
// and the poses still ahead, their times from now. Nothing when the plan has
// run out.
std::optional<LocalPlannerOutput> shiftedPlan(const StoredPlan& plan, double elapsed);

// True when `command`, held one control period from `pose` and then braked
// to rest at the limits, keeps the robot's centre at least min(clearance,
// its clearance now) from the walls (clearance: the radius and a margin). The shifted plan is open loop: once the
// robot has drifted from it, its twists can steer into a wall, so the
// fallback replays it only while this holds, and brakes otherwise.
bool commandKeepsClear(const Pose2& pose, const Twist& command, const sim::DiffDriveLimits& limits,
                       double period, const sim::DistanceField& field, double clearance);

// The largest speed of the same sign as command.v, at most |command.v|, that
// commandKeepsClear accepts with command.w (found to 1 % of |command.v| by
// bisection); command.v itself when it is accepted. Turning in place always
// keeps what the robot has, so 0 is the floor.
double admissibleSpeed(const Pose2& pose, const Twist& command, const sim::DiffDriveLimits& limits, double period,
                       const sim::DistanceField& field, double clearance);

// One control period of braking from `twist` at the acceleration limits, and
// the braking trajectory to rest (every period).
LocalPlannerOutput safeStop(const Pose2& pose, const Twist& twist, const sim::DiffDriveLimits& limits,
                            double period);

}  // namespace lookout::planner
