// Exact unicycle integration of a constant twist.

#include "lookout/planner/rollout.hpp"

#include <cmath>

namespace lookout::planner {

TimedTrajectory rolloutTwist(const Pose2& start, const Twist& twist, double horizon, double dt) {
  TimedTrajectory trajectory;
  const bool finite = std::isfinite(start.x) && std::isfinite(start.y) &&
                      std::isfinite(start.yaw) && std::isfinite(twist.v) &&
                      std::isfinite(twist.w) && std::isfinite(horizon);
  if (!finite || !(dt > 0.0) || horizon < 0.0) return trajectory;

  const double whole_steps = std::floor(horizon / dt + 1e-9);
  if (whole_steps > 1e5) return trajectory;  // not a plan anyone asked for
  const int steps = static_cast<int>(whole_steps);
  trajectory.reserve(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    // Straight when w is ~0, else on the circle of radius v / w.
    Pose2 pose;
    const double yaw = start.yaw + twist.w * t;
    if (std::abs(twist.w) < 1e-9) {
      pose.x = start.x + twist.v * t * std::cos(start.yaw);
      pose.y = start.y + twist.v * t * std::sin(start.yaw);
    } else {
      const double r = twist.v / twist.w;
      pose.x = start.x + r * (std::sin(yaw) - std::sin(start.yaw));
      pose.y = start.y - r * (std::cos(yaw) - std::cos(start.yaw));
    }
    pose.yaw = sim::wrapAngle(yaw);
    trajectory.push_back({pose, t});
  }
  return trajectory;
}

}  // namespace lookout::planner
