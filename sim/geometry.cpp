// Plain 2D geometry: small exact predicates shared by every layer, written
// out here once so that each layer does not grow its own variant.

#include "lookout/sim/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::sim {

double wrapAngle(double angle) {
  const double two_pi = 2.0 * kPi;
  double a = std::fmod(angle + kPi, two_pi);
  if (a < 0.0) a += two_pi;
  if (a >= two_pi) a -= two_pi;  // fmod rounding can land exactly on 2 pi
  return a - kPi;
}

double distanceToSegment(const Vec2& p, const Segment& s) {
  const Vec2 d = s.b - s.a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0.0) return (p - s.a).norm();
  const double t = std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0);
  return (p - (s.a + t * d)).norm();
}

double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool pointInPolygon(const Vec2& p, const Polygon& polygon) {
  const auto& pts = polygon.points;
  const std::size_t n = pts.size();
  if (n == 0) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[j];
    // The boundary counts as inside.
    if (distanceToSegment(p, {a, b}) <= 1e-12) return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

namespace {

int orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double v = cross(a, b, c);
  return (v > 0.0) - (v < 0.0);
}

// q lies within the bounding box of (a, b): used once the three are collinear.
bool withinBox(const Vec2& a, const Vec2& b, const Vec2& q) {
  return q.x() >= std::min(a.x(), b.x()) && q.x() <= std::max(a.x(), b.x()) &&
         q.y() >= std::min(a.y(), b.y()) && q.y() <= std::max(a.y(), b.y());
}

}  // namespace

bool segmentsIntersect(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const int o1 = orientation(p1, p2, q1);
  const int o2 = orientation(p1, p2, q2);
  const int o3 = orientation(q1, q2, p1);
  const int o4 = orientation(q1, q2, p2);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && withinBox(p1, p2, q1)) return true;
  if (o2 == 0 && withinBox(p1, p2, q2)) return true;
  if (o3 == 0 && withinBox(q1, q2, p1)) return true;
  if (o4 == 0 && withinBox(q1, q2, p2)) return true;
  return false;
}

double signedArea(const Polygon& polygon) {
  const auto& pts = polygon.points;
  const std::size_t n = pts.size();
  double twice = 0.0;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    twice += pts[j].x() * pts[i].y() - pts[i].x() * pts[j].y();
  }
  return 0.5 * twice;
}

bool isConvex(const Polygon& polygon) {
  const auto& pts = polygon.points;
  const std::size_t n = pts.size();
  if (n < 3) return false;
  int sign = 0;
  double turning = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = pts[i];
    const Vec2& b = pts[(i + 1) % n];
    const Vec2& c = pts[(i + 2) % n];
    const double turn = cross(a, b, c);
    const int s = (turn > 0.0) - (turn < 0.0);
    if (s != 0) {
      if (sign != 0 && s != sign) return false;
      sign = s;
    }
    const Vec2 e1 = b - a;
    const Vec2 e2 = c - b;
    turning += std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));
  }
  // Same-sign turns that wind more than once make a star, not a convex polygon.
  return sign != 0 && std::abs(std::abs(turning) - 2.0 * kPi) < 1e-6;
}

}  // namespace lookout::sim
