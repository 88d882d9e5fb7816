#include "lookout/perception/wall_prediction.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::perception {

namespace {

// Below this share of the speed left along the wall, the person stops.
constexpr double kMinAlongShare = 0.2;
// Times are sums of steps: a remainder smaller than this is rounding.
constexpr double kTimeTolerance = 1e-9;

// One step of h seconds; may turn or stop the velocity.
void walk(Vec2& position, Vec2& velocity, double h, const WallPredictionInput& input,
          const sim::DistanceField& field) {
  const double speed = velocity.norm();
  if (!(speed > 0.0)) return;
  const Vec2 straight = position + velocity * h;
  if (field.clearanceAtLeast(straight, input.radius + input.wall_margin)) {
    position = straight;
    return;
  }
  Vec2 away = field.awayFromObstacle(straight);
  if (away.isZero()) away = field.awayFromObstacle(position);
  const double into = velocity.dot(away);
  if (into < 0.0) {
    const Vec2 along = velocity - into * away;
    const double along_speed = along.norm();
    if (along_speed < kMinAlongShare * speed) {
      velocity = Vec2::Zero();
      return;
    }
    velocity = along * (speed / along_speed);
  }
  const Vec2 turned = position + velocity * h;
  if (!field.clearanceAtLeast(turned, input.radius)) {
    velocity = Vec2::Zero();
    return;
  }
  position = turned;
}

}  // namespace

std::vector<Pose2> predictAlongWalls(const WallPredictionInput& input, const sim::DistanceField* field,
                                     double start, double dt, int steps) {
  std::vector<Pose2> poses;
  poses.reserve(static_cast<std::size_t>(std::max(steps, 0)) + 1);
  // Until the first turn the poses are the straight line's, computed as a
  // straight prediction computes them (position + velocity * time), so that a
  // track that never nears a wall is predicted exactly as before.
  const bool moving = field != nullptr && input.velocity.norm() > 0.0;
  bool straight = true;
  Vec2 position = input.position;
  Vec2 velocity = input.velocity;
  double yaw = input.yaw;
  double t = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double target = start + k * dt;
    while (moving && target - t > kTimeTolerance) {
      const double h = std::min(dt, target - t);
      if (straight) {
        const Vec2 next = input.position + input.velocity * (t + h);
        if (field->clearanceAtLeast(next, input.radius + input.wall_margin)) {
          position = next;
          t += h;
          continue;
        }
        straight = false;
      }
      walk(position, velocity, h, input, *field);
      t += h;
    }
    if (straight) {
      const Vec2 p = input.position + input.velocity * target;
      poses.push_back(Pose2{p.x(), p.y(), input.yaw});
      continue;
    }
    if (velocity.norm() > 1e-3) yaw = std::atan2(velocity.y(), velocity.x());
    poses.push_back(Pose2{position.x(), position.y(), yaw});
  }
  return poses;
}

}  // namespace lookout::perception
