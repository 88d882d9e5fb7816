#pragma once
// What the band planner sends when a solve fails: the last good plan moved on
// by the time since it was made, or, when there is none young enough, a stop
// that decelerates within the acceleration limits. Never a NaN.

#include <optional>
#include <vector>

#include "planner/local_planner.hpp"
#include "sim/diff_drive.hpp"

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

// One control period of braking from `twist` at the acceleration limits, and
// the braking trajectory to rest (every period).
LocalPlannerOutput safeStop(const Pose2& pose, const Twist& twist, const sim::DiffDriveLimits& limits,
                            double period);

}  // namespace lookout::planner
