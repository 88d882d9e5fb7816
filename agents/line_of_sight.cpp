// Line of sight and field of view. The segment is first clipped to the grid's
// rectangle (Liang-Barsky): cells beyond the grid never block, and clipping
// bounds the walk by the grid's size however far the end points lie.

#include "lookout/agents/line_of_sight.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::agents {

namespace {

// Clips the segment a-b to the box [lo, hi]; false when it misses the box.
bool clipToBox(const Vec2& lo, const Vec2& hi, Vec2& a, Vec2& b) {
  const Vec2 d = b - a;
  double t0 = 0.0;
  double t1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    if (d[axis] == 0.0) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    double ta = (lo[axis] - a[axis]) / d[axis];
    double tb = (hi[axis] - a[axis]) / d[axis];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  const Vec2 start = a;
  a = start + t0 * d;
  b = start + t1 * d;
  return true;
}

}  // namespace

bool lineOfSight(const sim::OccupancyGrid& grid, const Vec2& a, const Vec2& b) {
  if (!a.allFinite() || !b.allFinite()) return false;
  const Vec2 lo = grid.origin();
  const Vec2 hi = lo + Vec2(grid.widthMeters(), grid.heightMeters());
  Vec2 from = a;
  Vec2 to = b;
  if (grid.width() == 0 || grid.height() == 0 || !clipToBox(lo, hi, from, to)) return true;
  bool clear = true;
  traverseCells(grid, from, to, [&](int cx, int cy) {
    if (grid.inBounds(cx, cy) && grid.blocked(cx, cy)) clear = false;
    return clear;
  });
  return clear;
}

bool inFieldOfView(const Vec2& eye, double heading, double fov, double range, const Vec2& target) {
  const Vec2 d = target - eye;
  const double distance = d.norm();
  if (!(distance <= range)) return false;  // also false for NaN
  if (distance == 0.0) return true;
  const double off_heading = std::abs(sim::wrapAngle(std::atan2(d.y(), d.x()) - heading));
  return off_heading <= 0.5 * fov;
}

}  // namespace lookout::agents
