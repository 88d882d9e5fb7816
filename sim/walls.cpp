// Scenario walls to polygons, and polygons onto the grid. A cell is marked
// when its square and a polygon share positive area, computed exactly by
// clipping the polygon to the cell: no sampling, so a wall thinner than a cell
// still marks every cell it passes through, and the marked cells of a
// connected wall are 4-connected (nothing leaks through a diagonal).

#include "lookout/sim/walls.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lookout/sim/input_error.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::sim {

namespace {

Polygon counterClockwise(Polygon polygon) {
  if (signedArea(polygon) < 0.0) std::reverse(polygon.points.begin(), polygon.points.end());
  return polygon;
}

Polygon segmentPolygon(const WallSegment& s) {
  const Vec2 d = s.b - s.a;
  const double length = d.norm();
  const Vec2 dir = length > 1e-12 ? Vec2(d / length) : Vec2(1.0, 0.0);
  const Vec2 half_normal = 0.5 * s.thickness * Vec2(-dir.y(), dir.x());
  // A zero-length segment becomes a square of side thickness.
  const Vec2 a = length > 1e-12 ? s.a : Vec2(s.a - 0.5 * s.thickness * dir);
  const Vec2 b = length > 1e-12 ? s.b : Vec2(s.a + 0.5 * s.thickness * dir);
  return counterClockwise({{a - half_normal, b - half_normal, b + half_normal, a + half_normal}});
}

Polygon boxPolygon(const WallBox& box) {
  const double c = std::cos(box.yaw);
  const double s = std::sin(box.yaw);
  const Vec2 hx = 0.5 * box.size.x() * Vec2(c, s);
  const Vec2 hy = 0.5 * box.size.y() * Vec2(-s, c);
  return counterClockwise(
      {{box.center - hx - hy, box.center + hx - hy, box.center + hx + hy, box.center - hx + hy}});
}

// Sutherland-Hodgman against one axis-aligned half-plane: keeps the part with
// coordinate `axis` >= bound (keep_above) or <= bound. Correct for concave
// subjects as far as area goes, which is all we need.
std::vector<Vec2> clipAxis(const std::vector<Vec2>& in, int axis, double bound, bool keep_above) {
  std::vector<Vec2> out;
  const std::size_t n = in.size();
  if (n == 0) return out;
  out.reserve(n + 4);
  auto inside = [&](const Vec2& p) { return keep_above ? p[axis] >= bound : p[axis] <= bound; };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& cur = in[i];
    const Vec2& prev = in[(i + n - 1) % n];
    const bool cur_in = inside(cur);
    const bool prev_in = inside(prev);
    if (cur_in != prev_in) {
      const double t = (bound - prev[axis]) / (cur[axis] - prev[axis]);
      Vec2 q = prev + t * (cur - prev);
      q[axis] = bound;
      out.push_back(q);
    }
    if (cur_in) out.push_back(cur);
  }
  return out;
}

double absArea(const std::vector<Vec2>& pts) {
  double twice = 0.0;
  for (std::size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    twice += pts[j].x() * pts[i].y() - pts[i].x() * pts[j].y();
  }
  return 0.5 * std::abs(twice);
}

void rasterizePolygon(const Polygon& polygon, OccupancyGrid& grid) {
  if (polygon.points.size() < 3 || grid.width() == 0 || grid.height() == 0) return;
  for (const Vec2& p : polygon.points) {
    if (!p.allFinite()) return;
  }
  const double res = grid.resolution();
  const Vec2& origin = grid.origin();
  // Shared area below this is rounding at a cell boundary, not overlap.
  const double min_area = 1e-9 * res * res;

  double y_min = polygon.points[0].y(), y_max = y_min;
  for (const Vec2& p : polygon.points) {
    y_min = std::min(y_min, p.y());
    y_max = std::max(y_max, p.y());
  }
  const int cy0 = std::max(0, grid.cellOf(Vec2(origin.x(), y_min)).y() - 1);
  const int cy1 = std::min(grid.height() - 1, grid.cellOf(Vec2(origin.x(), y_max)).y() + 1);
  for (int cy = cy0; cy <= cy1; ++cy) {
    // The polygon's part in this row, then cell by cell along it.
    const double row_lo = origin.y() + cy * res;
    const std::vector<Vec2> strip =
        clipAxis(clipAxis(polygon.points, 1, row_lo, true), 1, row_lo + res, false);
    if (strip.size() < 3 || absArea(strip) <= min_area) continue;
    double x_min = strip[0].x(), x_max = x_min;
    for (const Vec2& p : strip) {
      x_min = std::min(x_min, p.x());
      x_max = std::max(x_max, p.x());
    }
    const int cx0 = std::max(0, grid.cellOf(Vec2(x_min, origin.y())).x() - 1);
    const int cx1 = std::min(grid.width() - 1, grid.cellOf(Vec2(x_max, origin.y())).x() + 1);
    for (int cx = cx0; cx <= cx1; ++cx) {
      if (grid.at(cx, cy) == Cell::Occupied) continue;
      const double col_lo = origin.x() + cx * res;
      const std::vector<Vec2> piece = clipAxis(clipAxis(strip, 0, col_lo, true), 0, col_lo + res, false);
      if (piece.size() >= 3 && absArea(piece) > min_area) grid.set(cx, cy, Cell::Occupied);
    }
  }
}

}  // namespace

std::vector<Polygon> wallPolygons(const Walls& walls) {
  std::vector<Polygon> polygons;
  polygons.reserve(walls.segments.size() + walls.boxes.size() + walls.polygons.size());
  for (const WallSegment& s : walls.segments) polygons.push_back(segmentPolygon(s));
  for (const WallBox& b : walls.boxes) polygons.push_back(boxPolygon(b));
  for (const Polygon& p : walls.polygons) polygons.push_back(counterClockwise(p));
  return polygons;
}

void rasterizeWalls(const std::vector<Polygon>& polygons, OccupancyGrid& grid) {
  for (const Polygon& polygon : polygons) rasterizePolygon(polygon, grid);
}

OccupancyGrid gridForWalls(const std::vector<Polygon>& polygons, double resolution, double margin) {
  // The scenario reader checks both against map.resolution's and map.margin's rules.
  LOOKOUT_CHECK(resolution > 0.0 && std::isfinite(resolution), "the walls' grid resolution must be > 0");
  LOOKOUT_CHECK(margin >= 0.0 && std::isfinite(margin), "the walls' grid margin must be >= 0");
  Vec2 lo(INFINITY, INFINITY);
  Vec2 hi(-INFINITY, -INFINITY);
  for (const Polygon& polygon : polygons) {
    for (const Vec2& p : polygon.points) {
      LOOKOUT_CHECK(p.allFinite(), "wall coordinates must be finite (the reader refuses others)");
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (lo.x() > hi.x()) return OccupancyGrid(0, 0, resolution, Vec2::Zero());
  lo.array() -= margin;
  hi.array() += margin;
  // Origin on a multiple of the resolution, so that grids of the same walls
  // line up whatever the margin.
  const Vec2 origin(std::floor(lo.x() / resolution) * resolution, std::floor(lo.y() / resolution) * resolution);
  const double cells_x = std::ceil((hi.x() - origin.x()) / resolution);
  const double cells_y = std::ceil((hi.y() - origin.y()) / resolution);
  if (cells_x * cells_y > static_cast<double>(kMaxGridCells)) {
    char size[160];
    std::snprintf(size, sizeof(size), "%.0f x %.0f cells at %g m, more than the %lld a map may have", cells_x,
                  cells_y, resolution, kMaxGridCells);
    throw InputError("", 0, "resolution",
                     std::string("the walls span too large an area for the resolution: ") + size);
  }
  OccupancyGrid grid(std::max(1, static_cast<int>(cells_x)), std::max(1, static_cast<int>(cells_y)),
                     resolution, origin);
  rasterizeWalls(polygons, grid);
  return grid;
}

}  // namespace lookout::sim
