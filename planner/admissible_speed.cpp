#include "lookout/planner/admissible_speed.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::planner {

namespace {

double towards(double x, double target, double step) { return x + std::clamp(target - x, -step, step); }

}  // namespace

bool brakingKeepsClear(const Pose2& pose, const Twist& twist, const Twist& command,
                       const sim::DiffDriveLimits& limits, double period, const sim::DistanceField& field,
                       double clearance) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw) || !std::isfinite(command.v) ||
      !std::isfinite(command.w)) {
    return false;
  }
  constexpr double kDt = 0.02;
  const double floor = std::min(clearance, field.clearance(pose.position())) - 1e-3;
  double v = std::isfinite(twist.v) ? twist.v : 0.0;
  double w = std::isfinite(twist.w) ? twist.w : 0.0;
  Pose2 p = pose;
  // The clearance is a distance to a set, so it changes by no more than the
  // robot moves: within `slack` of a point whose clearance exceeds the floor
  // by slack, every point is clear too and is not looked up (the same answer
  // as looking up every point, for a fraction of the look-ups). Off the grid
  // the clearance drops to 0, so the slack also stays within the grid.
  const sim::OccupancyGrid& grid = field.grid();
  const double x0 = grid.origin().x(), y0 = grid.origin().y();
  const double x1 = x0 + grid.widthMeters(), y1 = y0 + grid.heightMeters();
  double slack = 0.0;  // m the robot may still move without a look-up
  const int held = std::max(1, static_cast<int>(std::lround(period / kDt)));
  for (int i = 0; i < held + 1000; ++i) {
    const double target_v = i < held ? command.v : 0.0;
    if (i >= held && v == 0.0) break;
    v = towards(v, target_v, limits.max_linear_accel * kDt);
    w = towards(w, command.w, limits.max_angular_accel * kDt);
    p.x += v * kDt * std::cos(p.yaw);
    p.y += v * kDt * std::sin(p.yaw);
    p.yaw += w * kDt;
    slack -= std::abs(v) * kDt;
    if (slack > 0.0) continue;
    const double c = field.clearance(p.position());
    if (c < floor) return false;
    const double edge = std::min(std::min(p.x - x0, x1 - p.x), std::min(p.y - y0, y1 - p.y));
    slack = std::min(c - floor, edge) - 1e-9;
  }
  return true;
}

}  // namespace lookout::planner
