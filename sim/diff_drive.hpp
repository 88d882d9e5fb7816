#pragma once
// The differential-drive base: a commanded twist is clipped to the speed
// limits, then the applied twist moves towards it no faster than the
// acceleration limits allow. The episode hands the applied twist to the world.

#include "lookout/sim/field_list.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::sim {

// Defaults are the paper's PR2 (see ../shared/DESIGN.md).
struct DiffDriveLimits {
  double max_forward = 0.7;   // m/s
  double max_backward = 0.4;  // m/s, magnitude
  double max_turn = 1.2;      // rad/s, magnitude
  double max_linear_accel = 0.3;   // m/s^2
  double max_angular_accel = 0.4;  // rad/s^2
};

// The `robot.limits` keys.
const FieldListOf<DiffDriveLimits>& diffDriveLimitsFields();

class DiffDrive {
 public:
  explicit DiffDrive(const DiffDriveLimits& limits = {});

  // Sets the target; non-finite values are treated as zero (a safe stop).
  void command(const Twist& target);

  // Moves the applied twist towards the target over dt, returns it.
  Twist step(double dt);

  const Twist& applied() const { return applied_; }
  const Twist& target() const { return target_; }
  const DiffDriveLimits& limits() const { return limits_; }

  // The twist clipped to the speed limits alone.
  Twist clip(const Twist& twist) const;

  // World-frame linear velocity for the applied twist at heading yaw.
  Vec2 worldVelocity(double yaw) const;

 private:
  DiffDriveLimits limits_;
  Twist target_;
  Twist applied_;
};

// Odometry from the robot's body: pose, twist and distance travelled.
struct Odometry {
  Pose2 pose;
  Twist twist;
  double distance = 0.0;  // m, path length so far
};

// Moves odometry to the body's new pose and twist, adding the straight-line
// step to the distance. Start with odometry.pose set to the start pose.
void advanceOdometry(Odometry& odometry, const Pose2& pose, const Twist& twist);

}  // namespace lookout::sim
