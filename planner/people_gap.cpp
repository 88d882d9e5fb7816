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

namespace {

double peopleAdmissibleSpeedAmong(const Pose2& pose, const Twist& twist, const Twist& command,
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

}  // namespace

double peopleAdmissibleSpeed(const Pose2& pose, const Twist& twist, const Twist& command,
                             const sim::DiffDriveLimits& limits, double period, double radius,
                             const std::vector<PlannedHuman>& humans, double prediction, double margin) {
  // Only people the roll-outs could bring within the margin can decide: the
  // robot moves at most `reach` while braking from any speed up to the
  // larger of the twist's and the command's (held for the period and a step,
  // then braked, v^2 / 2a and a step more), each person at most their speed
  // times the prediction. One farther off keeps more than the margin in
  // every roll-out, so leaving them out changes no answer (the floor below
  // is min(margin, ...) either way) and saves their look at every step.
  const double fastest = std::max(std::abs(std::isfinite(twist.v) ? twist.v : 0.0), std::abs(command.v));
  const double accel = limits.max_linear_accel;
  if (!(accel > 0.0) || !std::isfinite(fastest)) {
    return peopleAdmissibleSpeedAmong(pose, twist, command, limits, period, radius, humans, prediction, margin);
  }
  const double reach = fastest * (period + 2.0 * kBrakingStep) + fastest * fastest / (2.0 * accel);
  std::vector<PlannedHuman> near;
  for (const PlannedHuman& h : humans) {
    const double walk = h.velocity.allFinite() ? h.velocity.norm() * std::max(prediction, 0.0) : 0.0;
    const double gap = (h.position - pose.position()).norm() - radius - h.radius;
    if (!(gap > margin + reach + walk + 0.01)) near.push_back(h);  // a NaN stays in, as the roll-out reads it
  }
  return peopleAdmissibleSpeedAmong(pose, twist, command, limits, period, radius, near, prediction, margin);
}

}  // namespace lookout::planner
