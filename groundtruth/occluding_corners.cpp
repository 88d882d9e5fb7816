#include "lookout/groundtruth/occluding_corners.hpp"

#include <cmath>

namespace lookout::groundtruth {

Vec2 Sweep::end(std::size_t i) const {
  return sensor.position() + ranges[i] * Vec2(std::cos(angles[i]), std::sin(angles[i]));
}

Sweep sweepView(const sim::OccupancyGrid& grid, const Pose2& sensor, const SensorView& view, double step) {
  Sweep s;
  s.sensor = sensor;
  const int rays = static_cast<int>(std::floor(view.field_of_view / step + 1e-9)) + 1;
  s.angles.reserve(rays);
  s.ranges.reserve(rays);
  for (int i = 0; i < rays; ++i) {
    const double a = sensor.yaw - view.field_of_view / 2.0 + i * step;
    s.angles.push_back(a);
    s.ranges.push_back(castRay(grid, sensor.position(), a, view.range));
  }
  return s;
}

std::vector<OccludingCorner> occludingCorners(const Sweep& sweep, const CornerLimits& limits) {
  std::vector<OccludingCorner> corners;
  for (std::size_t i = 0; i + 1 < sweep.ranges.size(); ++i) {
    const Vec2 a = sweep.end(i), b = sweep.end(i + 1);
    if ((a - b).norm() <= limits.gap) continue;
    const bool first_nearer = sweep.ranges[i] < sweep.ranges[i + 1];
    OccludingCorner c;
    c.ray = first_nearer ? i : i + 1;
    c.corner = first_nearer ? a : b;
    c.far = first_nearer ? b : a;
    c.hidden_side = first_nearer ? 1 : -1;
    c.bearing = sim::wrapAngle(sweep.angles[c.ray] - sweep.sensor.yaw);
    if (sweep.ranges[c.ray] > limits.max_distance || std::abs(c.bearing) > limits.max_bearing) continue;
    bool seen = false;
    for (const OccludingCorner& other : corners) seen = seen || (other.corner - c.corner).norm() < 0.2;
    if (!seen) corners.push_back(c);
  }
  return corners;
}

}  // namespace lookout::groundtruth
