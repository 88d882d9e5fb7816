// Exact Euclidean distance transform (Felzenszwalb and Huttenlocher, "Distance
// Transforms of Sampled Functions", 2012), carrying the nearest obstacle cell
// through both passes. Squared distances are in whole cells, held as integers,
// so the transform is exact. Clearance from a point then compares the point
// against the squares of the few obstacle cells stored around it.

#include "sim/distance_field.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

namespace lookout::sim {

namespace {

constexpr std::int64_t kNone = -1;

// Distance from point u to the unit square [ox, ox + 1] x [oy, oy + 1], all in
// cell units; also returns the closest point of the square.
double pointToCellSquare(const Vec2& u, int ox, int oy, Vec2* closest = nullptr) {
  const double qx = std::min(std::max(u.x(), double(ox)), double(ox) + 1.0);
  const double qy = std::min(std::max(u.y(), double(oy)), double(oy) + 1.0);
  if (closest) *closest = Vec2(qx, qy);
  return std::hypot(u.x() - qx, u.y() - qy);
}

}  // namespace

DistanceField::DistanceField(const OccupancyGrid& grid) : grid_(grid) {
  const int w = grid.width();
  const int h = grid.height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  nearest_.assign(n, -1);
  if (n == 0) return;

  // Pass 1, along each column: vertical distance to the nearest obstacle in
  // the column (two sweeps), and that obstacle's row.
  std::vector<int> col_row(n, -1);  // row of the nearest obstacle in the column
  for (int cx = 0; cx < w; ++cx) {
    int last = -1;
    for (int cy = 0; cy < h; ++cy) {
      if (grid.at(cx, cy) != Cell::Free) last = cy;
      col_row[grid.index(cx, cy)] = last;
    }
    last = -1;
    for (int cy = h - 1; cy >= 0; --cy) {
      if (grid.at(cx, cy) != Cell::Free) last = cy;
      const int i = grid.index(cx, cy);
      if (last >= 0 && (col_row[i] < 0 || last - cy < cy - col_row[i])) col_row[i] = last;
    }
  }

  // Pass 2, along each row: lower envelope of the parabolas
  // (x - q)^2 + f(q), f(q) = squared vertical distance in column q.
  std::vector<int> sites(w);
  std::vector<double> bounds(w + 1);
  std::vector<std::int64_t> f(w);
  for (int cy = 0; cy < h; ++cy) {
    for (int q = 0; q < w; ++q) {
      const int r = col_row[grid.index(q, cy)];
      f[q] = r < 0 ? kNone : std::int64_t(r - cy) * (r - cy);
    }
    int k = -1;
    for (int q = 0; q < w; ++q) {
      if (f[q] == kNone) continue;
      if (k < 0) {
        k = 0;
        sites[0] = q;
        bounds[0] = -std::numeric_limits<double>::infinity();
        bounds[1] = std::numeric_limits<double>::infinity();
        continue;
      }
      // Drop the parabolas the new one hides (bounds[0] is -inf, so k >= 0).
      double s = 0.0;
      for (;;) {
        const int v = sites[k];
        s = double((f[q] + std::int64_t(q) * q) - (f[v] + std::int64_t(v) * v)) / double(2 * (q - v));
        if (s > bounds[k]) break;
        --k;
      }
      ++k;
      sites[k] = q;
      bounds[k] = s;
      bounds[k + 1] = std::numeric_limits<double>::infinity();
    }
    if (k < 0) continue;  // no obstacle anywhere in the grid
    int j = 0;
    for (int x = 0; x < w; ++x) {
      while (bounds[j + 1] < x) ++j;
      const int q = sites[j];
      nearest_[grid.index(x, cy)] = grid.index(q, col_row[grid.index(q, cy)]);
    }
  }
}

CellIndex DistanceField::nearestObstacle(int cx, int cy) const {
  if (!grid_.inBounds(cx, cy)) return {-1, -1};
  const int i = nearest_[grid_.index(cx, cy)];
  if (i < 0) return {-1, -1};
  return {i % grid_.width(), i / grid_.width()};
}

double DistanceField::cellDistance(int cx, int cy) const {
  if (!grid_.inBounds(cx, cy)) return 0.0;
  const CellIndex o = nearestObstacle(cx, cy);
  if (o.x() < 0) return std::numeric_limits<double>::infinity();
  return grid_.resolution() * std::hypot(double(o.x() - cx), double(o.y() - cy));
}

namespace {

struct SquareHit {
  double distance = std::numeric_limits<double>::infinity();  // cell units
  Vec2 closest = Vec2::Zero();                                // cell units
  bool found = false;
};

// The nearest obstacle square to p is among those stored for p's cell and its
// eight neighbours (checked against brute force in the tests).
SquareHit nearestSquare(const OccupancyGrid& grid, const std::vector<int>& nearest,
                               const Vec2& u, const CellIndex& c) {
  SquareHit best;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = c.x() + dx;
      const int ny = c.y() + dy;
      if (!grid.inBounds(nx, ny)) continue;
      const int i = nearest[grid.index(nx, ny)];
      if (i < 0) continue;
      Vec2 q;
      const double d = pointToCellSquare(u, i % grid.width(), i / grid.width(), &q);
      if (d < best.distance) {
        best.distance = d;
        best.closest = q;
        best.found = true;
      }
    }
  }
  return best;
}

}  // namespace

double DistanceField::clearance(const Vec2& p) const {
  const CellIndex c = grid_.cellOf(p);
  if (!grid_.inBounds(c.x(), c.y()) || grid_.at(c.x(), c.y()) != Cell::Free) return 0.0;
  const Vec2 u = (p - grid_.origin()) / grid_.resolution();
  const SquareHit hit = nearestSquare(grid_, nearest_, u, c);
  if (!hit.found) return std::numeric_limits<double>::infinity();
  return hit.distance * grid_.resolution();
}

Vec2 DistanceField::awayFromObstacle(const Vec2& p) const {
  const CellIndex c = grid_.cellOf(p);
  if (!grid_.inBounds(c.x(), c.y()) || grid_.at(c.x(), c.y()) != Cell::Free) return Vec2::Zero();
  const Vec2 u = (p - grid_.origin()) / grid_.resolution();
  const SquareHit hit = nearestSquare(grid_, nearest_, u, c);
  if (!hit.found || hit.distance <= 0.0) return Vec2::Zero();
  return (u - hit.closest) / hit.distance;
}

}  // namespace lookout::sim
