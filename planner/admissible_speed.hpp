#pragma once
// The admissible speed (DWA's admissible velocities): the largest speed, at
// most the commanded one, that a braking check accepts. Shared by the band
// planner's command and the simple follower's, each with its own check of
// what braking from a speed does; and the follower's check, also the one of
// pulling over (pull_over.hpp).

#include "lookout/sim/diff_drive.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

using sim::Pose2;
using sim::Twist;

// True when `command`, reached from `twist` within the limits and held for
// `period`, then braked to rest at max_linear_accel with its turn rate kept,
// keeps the robot's centre at least min(clearance, its clearance now) from
// the walls (integrated every 0.02 s).
bool brakingKeepsClear(const Pose2& pose, const Twist& twist, const Twist& command,
                       const sim::DiffDriveLimits& limits, double period, const sim::DistanceField& field,
                       double clearance);

// `speed` itself when keeps_clear(speed); otherwise the largest fraction of
// it found by seven halvings (to 1 %) whose speed keeps_clear accepts, times
// speed; 0 when none does.
template <typename KeepsClear>
double admissibleSpeedBy(double speed, KeepsClear&& keeps_clear) {
  if (keeps_clear(speed)) return speed;
  double good = 0.0, bad = 1.0;  // fractions of speed
  for (int i = 0; i < 7; ++i) {
    const double mid = 0.5 * (good + bad);
    (keeps_clear(mid * speed) ? good : bad) = mid;
  }
  return good * speed;
}

}  // namespace lookout::planner
