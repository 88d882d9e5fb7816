// Polyline helpers; plain loops over the points, no state.

#include "lookout/planner/polyline.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::planner {

double polylineLength(const std::vector<Vec2>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

PathProjection projectOntoPath(const std::vector<Vec2>& points, const Vec2& p) {
  PathProjection best;
  best.point = points.front();
  best.distance = (p - points.front()).norm();
  double start_of_segment = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Vec2 a = points[i];
    const Vec2 ab = points[i + 1] - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    const Vec2 q = a + t * ab;
    const double d = (p - q).norm();
    const double length = std::sqrt(length2);
    if (d < best.distance) {
      best.point = q;
      best.distance = d;
      best.arc_length = start_of_segment + t * length;
      best.segment = static_cast<int>(i);
    }
    start_of_segment += length;
  }
  return best;
}

Vec2 pointAtArcLength(const std::vector<Vec2>& points, double arc_length) {
  if (!(arc_length > 0.0)) return points.front();
  double start_of_segment = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double length = (points[i + 1] - points[i]).norm();
    if (arc_length <= start_of_segment + length && length > 0.0) {
      return points[i] + (points[i + 1] - points[i]) * ((arc_length - start_of_segment) / length);
    }
    start_of_segment += length;
  }
  return points.back();
}

Vec2 directionAtArcLength(const std::vector<Vec2>& points, double arc_length, double half_window) {
  const Vec2 d = pointAtArcLength(points, arc_length + half_window) - pointAtArcLength(points, arc_length - half_window);
  const double length = d.norm();
  if (!(length > 1e-9)) return Vec2::Zero();
  return d / length;
}

std::vector<Vec2> resamplePolyline(const std::vector<Vec2>& points, double max_step) {
  std::vector<Vec2> out;
  if (points.empty()) return out;
  out.push_back(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Vec2 a = points[i - 1];
    const Vec2 b = points[i];
    const double length = (b - a).norm();
    if (!(length > 0.0)) continue;
    const int pieces =
        max_step > 0.0 ? std::max(1, static_cast<int>(std::ceil(length / max_step))) : 1;
    for (int k = 1; k < pieces; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
    out.push_back(b);
  }
  return out;
}

}  // namespace lookout::planner
