#include "lookout/groundtruth/emergence_points.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::groundtruth {

namespace {

// Offsets on a 5 cm grid within 1.5 m, nearest first (ties in a fixed order).
const std::vector<Vec2>& searchOffsets() {
  static const std::vector<Vec2> offsets = [] {
    std::vector<Vec2> out;
    const int n = 30;
    for (int i = -n; i <= n; ++i) {
      for (int j = -n; j <= n; ++j) {
        if (i * i + j * j <= n * n) out.emplace_back(0.05 * i, 0.05 * j);
      }
    }
    std::stable_sort(out.begin(), out.end(), [](const Vec2& a, const Vec2& b) { return a.squaredNorm() < b.squaredNorm(); });
    return out;
  }();
  return offsets;
}

}  // namespace

std::optional<Vec2> emergencePoint(const sim::DistanceField& field, const Pose2& sensor, const SensorView& view,
                                   const OccludingCorner& corner, const HumanRules& rules) {
  for (const Vec2& offset : searchOffsets()) {
    const Vec2 c = corner.corner + offset;
    // Cheapest test first: the disc fits.
    if (field.clearance(c) < rules.radius) continue;
    if (labelInvisibleHuman(field, sensor, view, c, rules).label == HumanLabel::True) return c;
  }
  return std::nullopt;
}

std::vector<EmergencePoint> emergencePoints(const sim::DistanceField& field, const Sweep& sweep,
                                            const SensorView& view, const CornerLimits& limits,
                                            const HumanRules& rules) {
  std::vector<EmergencePoint> points;
  for (const OccludingCorner& corner : occludingCorners(sweep, limits)) {
    if (auto p = emergencePoint(field, sweep.sensor, view, corner, rules)) points.push_back({corner, *p});
  }
  return points;
}

}  // namespace lookout::groundtruth
