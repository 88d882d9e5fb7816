#include "lookout/planner/people_gap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lookout/planner/admissible_speed.hpp"

namespace lookout::planner {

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
  look(pose, 0.0);
  forEachBrakingStep(pose, twist, command, limits, period, [&](const Pose2& p, double, double t) {
    look(p, t);
    return true;
  });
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
