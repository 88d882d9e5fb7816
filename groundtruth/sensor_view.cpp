#include "lookout/groundtruth/sensor_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout::groundtruth {

double castRay(const sim::OccupancyGrid& grid, const Vec2& origin, double angle, double max_range) {
  const double res = grid.resolution();
  const Vec2 d(std::cos(angle), std::sin(angle));
  const Vec2 local = (origin - grid.origin()) / res;  // in cells
  int cx = static_cast<int>(std::floor(local.x()));
  int cy = static_cast<int>(std::floor(local.y()));
  if (grid.blocked(cx, cy)) return 0.0;
  const double inf = std::numeric_limits<double>::infinity();
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  // Ray parameter (m) at the next vertical and horizontal cell line, and per cell.
  const double dx = d.x() != 0.0 ? res / std::abs(d.x()) : inf;
  const double dy = d.y() != 0.0 ? res / std::abs(d.y()) : inf;
  double tx = d.x() != 0.0 ? ((d.x() > 0 ? cx + 1 - local.x() : local.x() - cx) * res) / std::abs(d.x()) : inf;
  double ty = d.y() != 0.0 ? ((d.y() > 0 ? cy + 1 - local.y() : local.y() - cy) * res) / std::abs(d.y()) : inf;
  while (true) {
    double t;
    if (tx < ty) {
      t = tx;
      cx += sx;
      tx += dx;
    } else {
      t = ty;
      cy += sy;
      ty += dy;
    }
    if (t >= max_range) return max_range;
    if (grid.blocked(cx, cy)) return t;
  }
}

sim::Polygon visibilityPolygon(const sim::OccupancyGrid& grid, const Pose2& sensor, const SensorView& view,
                               double step) {
  sim::Polygon polygon;
  const Vec2 o = sensor.position();
  polygon.points.push_back(o);
  const int rays = static_cast<int>(std::ceil(view.field_of_view / step)) + 1;
  for (int i = 0; i < rays; ++i) {
    const double a = sensor.yaw - view.field_of_view / 2.0 + std::min(i * step, view.field_of_view);
    const double r = castRay(grid, o, a, view.range);
    polygon.points.push_back(o + r * Vec2(std::cos(a), std::sin(a)));
  }
  return polygon;
}

bool discInView(const sim::OccupancyGrid& grid, const Pose2& sensor, const SensorView& view, const Vec2& centre,
                double radius) {
  const Vec2 o = sensor.position();
  const Vec2 to = centre - o;
  const double d = to.norm();
  if (d <= radius) return !grid.blocked(grid.cellOf(o).x(), grid.cellOf(o).y());  // the sensor is inside the disc
  if (d - radius >= view.range) return false;
  const double bearing = std::atan2(to.y(), to.x());
  const double half = std::asin(radius / d);
  const double step = std::clamp(0.01 / d, 1e-4, 2e-3);
  const int n = static_cast<int>(std::ceil(2.0 * half / step));
  for (int i = 0; i <= n; ++i) {
    const double phi = -half + 2.0 * half * i / std::max(n, 1);
    const double angle = bearing + phi;
    if (std::abs(sim::wrapAngle(angle - sensor.yaw)) > view.field_of_view / 2.0) continue;
    // Where this ray enters the disc.
    const double along = d * std::cos(phi);
    const double across2 = radius * radius - d * d * std::sin(phi) * std::sin(phi);
    const double enter = along - std::sqrt(std::max(across2, 0.0));
    if (enter >= view.range) continue;
    if (castRay(grid, o, angle, enter + 1e-9) > enter) return true;
  }
  return false;
}

}  // namespace lookout::groundtruth
