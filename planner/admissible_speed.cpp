#include "lookout/planner/admissible_speed.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::planner {

bool brakingKeepsClear(const Pose2& pose, const Twist& twist, const Twist& command,
                       const sim::DiffDriveLimits& limits, double period, const sim::DistanceField& field,
                       double clearance) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw) || !std::isfinite(command.v) ||
      !std::isfinite(command.w)) {
    return false;
  }
  const double floor = std::min(clearance, field.clearance(pose.position())) - 1e-3;
  // The clearance is a distance to a set, so it changes by no more than the
  // robot moves: within `slack` of a point whose clearance exceeds the floor
  // by slack, every point is clear too and is not looked up (the same answer
  // as looking up every point, for a fraction of the look-ups). Off the grid
  // the clearance drops to 0, so the slack also stays within the grid.
  const sim::OccupancyGrid& grid = field.grid();
  const double x0 = grid.origin().x(), y0 = grid.origin().y();
  const double x1 = x0 + grid.widthMeters(), y1 = y0 + grid.heightMeters();
  double slack = 0.0;  // m the robot may still move without a look-up
  return forEachBrakingStep(pose, twist, command, limits, period, [&](const Pose2& p, double v, double) {
    slack -= std::abs(v) * kBrakingStep;
    if (slack > 0.0) return true;
    const double c = field.clearance(p.position());
    if (c < floor) return false;
    const double edge = std::min(std::min(p.x - x0, x1 - p.x), std::min(p.y - y0, y1 - p.y));
    slack = std::min(c - floor, edge) - 1e-9;
    return true;
  });
}

}  // namespace lookout::planner
