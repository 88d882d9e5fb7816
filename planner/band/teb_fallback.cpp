// Shifted last plan, or braking.

#include "lookout/planner/band/teb_fallback.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/planner/admissible_speed.hpp"

namespace lookout::planner {

namespace {

// |x| reduced by at most `step`, sign kept; zero for a non-finite x.
double towardsZero(double x, double step) {
  if (!std::isfinite(x)) return 0.0;
  const double magnitude = std::max(std::abs(x) - step, 0.0);
  return x < 0.0 ? -magnitude : magnitude;
}

// One control period of braking at the limits.
Twist braked(const Twist& t, const sim::DiffDriveLimits& limits, double period) {
  return {towardsZero(t.v, limits.max_linear_accel * period), towardsZero(t.w, limits.max_angular_accel * period)};
}

// The pose one period on at twist t.
void advance(Pose2& p, const Twist& t, double period) {
  p.x += t.v * period * std::cos(p.yaw);
  p.y += t.v * period * std::sin(p.yaw);
  p.yaw = sim::wrapAngle(p.yaw + t.w * period);
}

}  // namespace

std::optional<LocalPlannerOutput> shiftedPlan(const StoredPlan& plan, double elapsed) {
  const TimedTrajectory& poses = plan.trajectory;
  if (poses.size() < 2 || plan.twists.size() + 1 != poses.size() || !(elapsed >= 0.0)) {
    return std::nullopt;
  }
  // The interval under way at `elapsed`.
  std::size_t k = 0;
  while (k + 1 < poses.size() && poses[k + 1].t <= elapsed) ++k;
  if (k + 1 >= poses.size()) return std::nullopt;

  LocalPlannerOutput out;
  out.command = plan.twists[k];
  for (std::size_t i = k + 1; i < poses.size(); ++i) {
    out.trajectory.push_back({poses[i].pose, poses[i].t - elapsed});
  }
  return out;
}

bool commandKeepsClear(const Pose2& pose, const Twist& command, const sim::DiffDriveLimits& limits,
                       double period, const sim::DistanceField& field, double clearance) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) return false;
  const double floor = std::min(clearance, field.clearance(pose.position())) - 1e-3;
  Pose2 p = pose;
  Twist t{towardsZero(command.v, 0.0), towardsZero(command.w, 0.0)};
  for (int i = 0; i <= 100 && (i == 0 || t.v != 0.0 || t.w != 0.0); ++i) {
    if (i > 0) t = braked(t, limits, period);
    advance(p, t, period);
    if (field.clearance(p.position()) < floor) return false;
  }
  return true;
}

double admissibleSpeed(const Pose2& pose, const Twist& command, const sim::DiffDriveLimits& limits, double period,
                       const sim::DistanceField& field, double clearance) {
  return admissibleSpeedBy(command.v, [&](double speed) {
    return commandKeepsClear(pose, {speed, command.w}, limits, period, field, clearance);
  });
}

LocalPlannerOutput safeStop(const Pose2& pose, const Twist& twist, const sim::DiffDriveLimits& limits,
                            double period) {
  LocalPlannerOutput out;
  out.command = braked(twist, limits, period);
  // The braking, integrated period by period until at rest (bounded).
  const bool finite_pose = std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
  if (!finite_pose) return out;
  Pose2 p = pose;
  Twist t{towardsZero(twist.v, 0.0), towardsZero(twist.w, 0.0)};
  out.trajectory.push_back({p, 0.0});
  for (int i = 1; i <= 100 && (t.v != 0.0 || t.w != 0.0); ++i) {
    t = braked(t, limits, period);
    advance(p, t, period);
    out.trajectory.push_back({p, i * period});
  }
  return out;
}

}  // namespace lookout::planner
