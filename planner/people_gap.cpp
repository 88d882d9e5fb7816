#include "lookout/planner/people_gap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lookout/planner/admissible_speed.hpp"

namespace lookout::planner {

namespace {

double towards(double x, double target, double step) { return x + std::clamp(target - x, -step, step); }

}  // namespace

double brakingGapToPeople(const Pose2& pose, const Twist& twist, const Twist& command,
                          const sim::DiffDriveLimits& limits, double period, double radius,
                          const std::vector<PlannedHuman>& humans, double prediction) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw) || !std::isfinite(command.v) ||
      !std::isfinite(command.w)) {
    return -kInfinity;
  }
  double gap = kInfinity;
  auto look = [&](const Pose2& p, double t) {
    const double walked = std::min(t, std::max(prediction, 0.0));
    for (const PlannedHuman& h : humans) {
      if (!h.position.allFinite() || !std::isfinite(h.radius)) continue;
      const Vec2 at = h.velocity.allFinite() ? Vec2(h.position + walked * h.velocity) : h.position;
      gap = std::min(gap, (p.position() - at).norm() - radius - h.radius);
    }
  };
  constexpr double kDt = 0.02;
  double v = std::isfinite(twist.v) ? twist.v : 0.0;
  double w = std::isfinite(twist.w) ? twist.w : 0.0;
  Pose2 p = pose;
  look(p, 0.0);
  const int held = std::max(1, static_cast<int>(std::lround(period / kDt)));
  for (int i = 0; i < held + 1000; ++i) {
    const double target_v = i < held ? command.v : 0.0;
    if (i >= held && v == 0.0) break;
    v = towards(v, target_v, limits.max_linear_accel * kDt);
    w = towards(w, command.w, limits.max_angular_accel * kDt);
    p.x += v * kDt * std::cos(p.yaw);
    p.y += v * kDt * std::sin(p.yaw);
    p.yaw += w * kDt;
    look(p, (i + 1) * kDt);
  }
  return gap;
}

double peopleAdmissibleSpeed(const Pose2& pose, const Twist& twist, const Twist& command,
                             const sim::DiffDriveLimits& limits, double period, double radius,
                             const std::vector<PlannedHuman>& humans, double prediction, double margin) {
  if (humans.empty()) return command.v;
  const double at_once =
      brakingGapToPeople(pose, twist, {0.0, command.w}, limits, period, radius, humans, prediction);
  const double floor = std::min(margin, at_once) - 1e-9;
  return admissibleSpeedBy(command.v, [&](double speed) {
    return brakingGapToPeople(pose, twist, {speed, command.w}, limits, period, radius, humans, prediction) >= floor;
  });
}

}  // namespace lookout::planner
