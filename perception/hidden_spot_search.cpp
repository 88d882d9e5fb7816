#include "lookout/perception/hidden_spot_search.hpp"

#include <cmath>

#include "lookout/perception/lidar.hpp"

namespace lookout::perception {

bool discHiddenInScan(const Scan& scan, const Vec2& centre, double radius) {
  const Vec2 to = centre - scan.sensor_pose.position();
  const double d = to.norm();
  if (d <= radius) return false;  // the sensor is inside the disc
  const double bearing = bearingInScan(scan, centre);
  const double half = std::asin(radius / d);
  const int first = static_cast<int>(std::ceil((bearing - half - scan.angle_min) / scan.angle_increment));
  const int last = static_cast<int>(std::floor((bearing + half - scan.angle_min) / scan.angle_increment));
  for (int i = std::max(first, 0); i <= std::min(last, static_cast<int>(scan.ranges.size()) - 1); ++i) {
    const double phi = scan.angle(i) - bearing;
    const double across2 = radius * radius - d * d * std::sin(phi) * std::sin(phi);
    const double enter = d * std::cos(phi) - std::sqrt(std::max(across2, 0.0));
    if (scan.ranges[i] > enter) return false;
  }
  return true;
}

std::optional<InvisibleHuman> nearestHiddenSpot(const CornerPair& corner, const Scan& map_scan,
                                                const sim::DistanceField& field, const InvisibleHumanConfig& config) {
  const Vec2 robot = map_scan.sensor_pose.position();
  const double r = config.human_radius;
  const int rings = static_cast<int>(std::floor(config.search_radius / config.search_step));
  for (int k = 1; k <= rings; ++k) {
    // Ring k: radius k steps, points about one step apart, starting from the
    // direction of V2 so that ties go to the gap's side.
    const double radius = k * config.search_step;
    const int points = std::max(6, static_cast<int>(std::ceil(2.0 * sim::kPi * radius / config.search_step)));
    const Vec2 towards = corner.v2 - corner.v1;
    const double start = std::atan2(towards.y(), towards.x());
    for (int j = 0; j < points; ++j) {
      // 0, +1, -1, +2, -2, ... around from the start direction.
      const int step = (j + 1) / 2 * (j % 2 == 1 ? 1 : -1);
      const double a = start + step * 2.0 * sim::kPi / points;
      const Vec2 h = corner.v1 + radius * Vec2(std::cos(a), std::sin(a));
      if ((h - robot).norm() > map_scan.range_max) continue;
      if (field.clearance(h) < r) continue;
      if (!discHiddenInScan(map_scan, h, r + config.hidden_margin)) continue;
      InvisibleHuman human;
      human.position = h;
      human.yaw = std::atan2(robot.y() - h.y(), robot.x() - h.x());
      human.radius = r;
      return human;
    }
  }
  return std::nullopt;
}

}  // namespace lookout::perception
