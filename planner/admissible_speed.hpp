#pragma once
// The admissible speed (DWA's admissible velocities): the largest speed, at
// most the commanded one, that a braking check accepts. Shared by the band
// planner's command and the simple follower's, each with its own check of
// what braking from a speed does; and the follower's check, also the one of
// pulling over (pull_over.hpp).

#include <algorithm>
#include <cmath>

#include "lookout/sim/diff_drive.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

using sim::Pose2;
using sim::Twist;

// s: the step of the braking roll-outs below.
inline constexpr double kBrakingStep = 0.02;

// The braking roll-out both checks make: `command`, reached from `twist`
// within the limits (non-finite parts read as 0) and held for `period`, then
// braked to rest at max_linear_accel with its turn rate kept, integrated every
// kBrakingStep; visit(pose, v, t) is called after each step (t seconds in, v
// the speed then) until it returns false. True when no visit returned false.
template <typename Visit>
bool forEachBrakingStep(const Pose2& pose, const Twist& twist, const Twist& command,
                        const sim::DiffDriveLimits& limits, double period, Visit&& visit) {
  constexpr double kDt = kBrakingStep;
  auto towards = [](double x, double target, double step) { return x + std::clamp(target - x, -step, step); };
  double v = std::isfinite(twist.v) ? twist.v : 0.0;
  double w = std::isfinite(twist.w) ? twist.w : 0.0;
  Pose2 p = pose;
  const int held = std::max(1, static_cast<int>(std::lround(period / kDt)));
  for (int i = 0; i < held + 1000; ++i) {
    const double target_v = i < held ? command.v : 0.0;
    if (i >= held && v == 0.0) break;
    v = towards(v, target_v, limits.max_linear_accel * kDt);
    w = towards(w, command.w, limits.max_angular_accel * kDt);
    p.x += v * kDt * std::cos(p.yaw);
    p.y += v * kDt * std::sin(p.yaw);
    p.yaw += w * kDt;
    if (!visit(static_cast<const Pose2&>(p), v, (i + 1) * kDt)) return false;
  }
  return true;
}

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
