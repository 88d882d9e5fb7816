// Ear clipping (see triangulate.hpp): repeatedly cut off a convex corner whose
// triangle holds no other vertex.

#include "lookout/render/triangulate.hpp"

#include <algorithm>
#include <numeric>

namespace lookout::render {

namespace {

double cross2(const sim::Vec2& a, const sim::Vec2& b, const sim::Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool insideTriangle(const sim::Vec2& p, const sim::Vec2& a, const sim::Vec2& b, const sim::Vec2& c) {
  return cross2(a, b, p) >= 0.0 && cross2(b, c, p) >= 0.0 && cross2(c, a, p) >= 0.0;
}

}  // namespace

std::vector<sim::Vec2> triangulate(const sim::Polygon& polygon) {
  std::vector<sim::Vec2> out;
  const int n = static_cast<int>(polygon.points.size());
  if (n < 3) return out;

  // Work counter-clockwise.
  double area2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const sim::Vec2& a = polygon.points[i];
    const sim::Vec2& b = polygon.points[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  std::vector<int> ring(n);
  std::iota(ring.begin(), ring.end(), 0);
  if (area2 < 0.0) std::reverse(ring.begin(), ring.end());

  const auto& p = polygon.points;
  int guard = 0;  // a degenerate polygon can leave no ear: stop rather than loop
  while (ring.size() > 3 && guard < 2 * n * n) {
    ++guard;
    const int m = static_cast<int>(ring.size());
    bool clipped = false;
    for (int i = 0; i < m; ++i) {
      const int ia = ring[(i + m - 1) % m], ib = ring[i], ic = ring[(i + 1) % m];
      if (cross2(p[ia], p[ib], p[ic]) <= 0.0) continue;  // reflex or flat corner
      bool empty = true;
      for (int k = 0; k < m && empty; ++k) {
        const int j = ring[k];
        if (j == ia || j == ib || j == ic) continue;
        if (insideTriangle(p[j], p[ia], p[ib], p[ic])) empty = false;
      }
      if (!empty) continue;
      out.insert(out.end(), {p[ia], p[ib], p[ic]});
      ring.erase(ring.begin() + i);
      clipped = true;
      break;
    }
    if (!clipped) break;
  }
  if (ring.size() == 3 && cross2(p[ring[0]], p[ring[1]], p[ring[2]]) > 0.0) {
    out.insert(out.end(), {p[ring[0]], p[ring[1]], p[ring[2]]});
  }
  return out;
}

}  // namespace lookout::render
