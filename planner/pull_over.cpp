#include "lookout/planner/pull_over.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/planner/admissible_speed.hpp"
#include "lookout/planner/chord_clearance.hpp"
#include "lookout/planner/polyline.hpp"

namespace lookout::planner {

namespace {

constexpr double kArrived = 0.05;  // m from the spot
constexpr double kTurnInPlace = sim::kPi / 2.0;  // rad off the back: turn on the spot first

// +1 to pull over to the robot's left, -1 to its right (see the header).
double pullOverSide(const Vec2& robot, const Vec2& left, const Vec2& holder, const Vec2& moved) {
  const Vec2 to_robot = robot - holder;
  const double moved_by = moved.norm();
  const bool crossing = moved_by >= 0.1 && moved.dot(to_robot) < 0.5 * moved_by * to_robot.norm();
  if (crossing) return moved.dot(left) > 0.0 ? -1.0 : 1.0;
  return -1.0;
}

}  // namespace

bool pullOverWayClear(const Vec2& robot, double robot_radius, const Vec2& spot, double gap,
                      const std::vector<PlannedHuman>& humans) {
  for (const PlannedHuman& human : humans) {
    if (!human.position.allFinite() || !std::isfinite(human.radius)) continue;
    if ((human.position - robot).dot(spot - robot) <= 0.0) continue;  // not where the robot goes
    if (sim::distanceToSegment(human.position, {robot, spot}) < robot_radius + human.radius + gap) return false;
  }
  return true;
}

std::optional<Vec2> pullOverSpot(const Pose2& pose, double robot_radius, const Vec2& holder, const Vec2& moved,
                                 double clearance, double gap, const std::vector<PlannedHuman>& humans,
                                 const sim::DistanceField& field) {
  const Vec2 robot = pose.position();
  if (!robot.allFinite() || !std::isfinite(pose.yaw) || !holder.allFinite() || !moved.allFinite()) {
    return std::nullopt;
  }
  const Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
  const Vec2 left(-heading.y(), heading.x());
  const double side = pullOverSide(robot, left, holder, moved);
  const double floor = std::min(clearance, field.clearance(robot)) - 1e-3;
  const double from_holder = (holder - robot).norm();
  if (!(from_holder > 1e-9)) return std::nullopt;
  // The way to the spot, within 60 degrees of straight away from her.
  const Vec2 away = (robot - holder) / from_holder;
  if ((side * left - heading).dot(away) / std::sqrt(2.0) < 0.5) return std::nullopt;
  // 1.0, 0.95, ... 0.3 m, counted in whole steps so that no rounding skips one.
  for (int k = 20; k >= 6; --k) {
    const double aside = 0.05 * k;
    const Vec2 spot = robot - aside * heading + side * aside * left;
    if (field.clearance(spot) < clearance) continue;
    if (!chordKeepsClearance(field, robot, spot, floor)) continue;
    if (!pullOverWayClear(robot, robot_radius, spot, gap, humans)) continue;
    return spot;
  }
  return std::nullopt;
}

bool pullOverHolderPast(const LocalPlannerInput& input, int holder_id) {
  const auto holder = std::find_if(input.humans.begin(), input.humans.end(),
                                   [&](const PlannedHuman& h) { return h.id == holder_id; });
  if (holder == input.humans.end() || !holder->position.allFinite() || input.global_path == nullptr) return true;
  const std::vector<Vec2>& path = *input.global_path;
  const Vec2 robot = input.robot.pose.position();
  if (path.empty()) return true;
  // The path's direction at the robot's projection (+x where it has none).
  Vec2 along = directionAtArcLength(path, projectOntoPath(path, robot).arc_length);
  if (along.isZero()) along = Vec2(1.0, 0.0);
  return (holder->position - robot).dot(along) <= 0.0;
}

Twist pullOverStep(const LocalPlannerInput& input, const Vec2& spot, double robot_radius,
                   const sim::DiffDriveLimits& limits, double gap, double decel, double turn_gain, double clearance,
                   double period, bool keep_off_walls) {
  const Pose2& pose = input.robot.pose;
  if (!pullOverWayClear(pose.position(), robot_radius, spot, gap, input.humans)) return Twist{};
  Twist out = pullOverCommand(pose, spot, limits.max_backward, decel, limits, turn_gain);
  if (keep_off_walls && input.field != nullptr && out.v < 0.0) {
    const double w = out.w;
    out.v = admissibleSpeedBy(out.v, [&](double speed) {
      return brakingKeepsClear(pose, input.robot.twist, {speed, w}, limits, period, *input.field, clearance);
    });
  }
  return out;
}

Twist pullOverCommand(const Pose2& pose, const Vec2& spot, double speed, double decel,
                      const sim::DiffDriveLimits& limits, double turn_gain) {
  const Vec2 to_spot = spot - pose.position();
  const double distance = to_spot.norm();
  if (!(distance > kArrived) || !std::isfinite(distance)) return Twist{};
  // The robot's back faces yaw + pi; turning the robot turns its back alike.
  const double error = sim::wrapAngle(std::atan2(to_spot.y(), to_spot.x()) - (pose.yaw + sim::kPi));
  const double stoppable = std::sqrt(2.0 * limits.max_angular_accel * std::abs(error));
  const double max_turn = std::min(limits.max_turn, stoppable);
  if (std::abs(error) > kTurnInPlace) {
    return Twist{0.0, std::clamp(turn_gain * error, -max_turn, max_turn)};
  }
  double v = std::min({speed, limits.max_backward, std::sqrt(2.0 * decel * distance)});
  const double curvature = 2.0 * std::sin(error) / distance;  // of the back's arc through the spot
  if (std::abs(curvature) * v > max_turn) v = max_turn / std::abs(curvature);
  return Twist{-v, std::clamp(v * curvature, -max_turn, max_turn)};
}

}  // namespace lookout::planner
