// The differential-drive base: speed limits clip the command, acceleration
// limits shape the ramp from the applied twist towards it.

#include "lookout/sim/diff_drive.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::sim {

namespace {

double finiteOrZero(double v) { return std::isfinite(v) ? v : 0.0; }

double approach(double current, double target, double max_change) {
  return current + std::clamp(target - current, -max_change, max_change);
}

}  // namespace

DiffDrive::DiffDrive(const DiffDriveLimits& limits) : limits_(limits) {}

void DiffDrive::command(const Twist& target) {
  target_ = {finiteOrZero(target.v), finiteOrZero(target.w)};
}

Twist DiffDrive::clip(const Twist& twist) const {
  return {std::clamp(finiteOrZero(twist.v), -limits_.max_backward, limits_.max_forward),
          std::clamp(finiteOrZero(twist.w), -limits_.max_turn, limits_.max_turn)};
}

Twist DiffDrive::step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) return applied_;
  const Twist goal = clip(target_);
  applied_.v = approach(applied_.v, goal.v, limits_.max_linear_accel * dt);
  applied_.w = approach(applied_.w, goal.w, limits_.max_angular_accel * dt);
  return applied_;
}

Vec2 DiffDrive::worldVelocity(double yaw) const {
  return applied_.v * Vec2(std::cos(yaw), std::sin(yaw));
}

void advanceOdometry(Odometry& odometry, const Pose2& pose, const Twist& twist) {
  odometry.distance += (pose.position() - odometry.pose.position()).norm();
  odometry.pose = pose;
  odometry.twist = twist;
}

}  // namespace lookout::sim

namespace lookout::sim {

const FieldListOf<DiffDriveLimits>& diffDriveLimitsFields() {
  static const FieldListOf<DiffDriveLimits> list = [] {
    FieldListOf<DiffDriveLimits> l("The base's speed and acceleration limits (the paper's PR2).");
    l.number("max_forward", &DiffDriveLimits::max_forward, aboveUpTo(0.0, 10.0)).unitIs("m/s")
        .means("forward speed").from(FieldSource::Paper);
    l.number("max_backward", &DiffDriveLimits::max_backward, between(0.0, 10.0)).unitIs("m/s")
        .means("backward speed, a magnitude; 0: the base cannot reverse").from(FieldSource::Paper);
    l.number("max_turn", &DiffDriveLimits::max_turn, aboveUpTo(0.0, 20.0)).unitIs("rad/s")
        .means("turn rate, a magnitude").from(FieldSource::Paper);
    l.number("max_linear_accel", &DiffDriveLimits::max_linear_accel, aboveUpTo(0.0, 20.0)).unitIs("m/s^2")
        .means("linear acceleration and braking").from(FieldSource::Paper);
    l.number("max_angular_accel", &DiffDriveLimits::max_angular_accel, aboveUpTo(0.0, 100.0)).unitIs("rad/s^2")
        .means("angular acceleration").from(FieldSource::Paper);
    return l;
  }();
  return list;
}

}  // namespace lookout::sim
