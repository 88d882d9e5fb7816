// Exact Euclidean distance transform (Felzenszwalb and Huttenlocher, "Distance
// Transforms of Sampled Functions", 2012), carrying the nearest obstacle cell
// through both passes. Squared distances are in whole cells, held as integers,
// so the transform is exact.
//
// Clearance from a point to the obstacle squares is not given exactly by the
// nearest centres stored around the point (a square nearer by its face can
// have a farther centre), so it is computed exactly from its separable form:
// d^2 = min over columns of dx^2 + dy^2, dy from the nearest obstacle above
// and below in each column (stored per cell). Columns are scanned outwards
// from the point, starting from the bound that the stored nearest obstacles
// give, and stop once dx alone exceeds the best: the cost grows with the
// clearance in cells, and stays small near walls, where it matters.

#include "lookout/sim/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lookout::sim {

namespace {

constexpr std::int64_t kNone = -1;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Squared distance (cells) from u (cell units) to obstacle square (ox, oy);
// keeps it in best when strictly nearer. nearestSquare and nearestSquareAmong
// share it, so that both compute the same values.
inline void considerSquare(const OccupancyGrid& grid, const Vec2& u, int ox, int oy, double& best_d2,
                           DistanceField::SquareHit& best) {
  const double qx = std::clamp(u.x(), double(ox), double(ox) + 1.0);
  const double qy = std::clamp(u.y(), double(oy), double(oy) + 1.0);
  const double d2 = (u.x() - qx) * (u.x() - qx) + (u.y() - qy) * (u.y() - qy);
  if (d2 < best_d2) {
    best_d2 = d2;
    best.closest = grid.origin() + grid.resolution() * Vec2(qx, qy);
    best.found = true;
  }
}

}  // namespace

DistanceField::DistanceField(const OccupancyGrid& grid) : grid_(grid) {
  const int w = grid.width();
  const int h = grid.height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  nearest_.assign(n, -1);
  above_.assign(n, -1);
  below_.assign(n, -1);
  if (n == 0) return;

  // Pass 1, along each column: the nearest obstacle at or above and at or
  // below each cell (two sweeps); the nearer of the two is the column's
  // nearest.
  for (int cx = 0; cx < w; ++cx) {
    int last = -1;
    for (int cy = 0; cy < h; ++cy) {
      if (grid.at(cx, cy) != Cell::Free) last = cy;
      below_[grid.index(cx, cy)] = last;
    }
    last = -1;
    for (int cy = h - 1; cy >= 0; --cy) {
      if (grid.at(cx, cy) != Cell::Free) last = cy;
      above_[grid.index(cx, cy)] = last;
    }
  }
  auto columnNearest = [&](int cx, int cy) {
    const int i = grid.index(cx, cy);
    const int up = above_[i];
    const int down = below_[i];
    if (up < 0) return down;
    if (down < 0) return up;
    return up - cy < cy - down ? up : down;
  };

  // Pass 2, along each row: lower envelope of the parabolas
  // (x - q)^2 + f(q), f(q) = squared vertical distance in column q.
  std::vector<int> sites(w);
  std::vector<int> site_rows(w);
  std::vector<double> bounds(w + 1);
  std::vector<std::int64_t> f(w);
  std::vector<int> rows(w);
  for (int cy = 0; cy < h; ++cy) {
    for (int q = 0; q < w; ++q) {
      rows[q] = columnNearest(q, cy);
      f[q] = rows[q] < 0 ? kNone : std::int64_t(rows[q] - cy) * (rows[q] - cy);
    }
    int k = -1;
    for (int q = 0; q < w; ++q) {
      if (f[q] == kNone) continue;
      if (k < 0) {
        k = 0;
        sites[0] = q;
        bounds[0] = -kInf;
        bounds[1] = kInf;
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
      bounds[k + 1] = kInf;
    }
    if (k < 0) continue;  // no obstacle anywhere in the grid
    int j = 0;
    for (int x = 0; x < w; ++x) {
      while (bounds[j + 1] < x) ++j;
      const int q = sites[j];
      nearest_[grid.index(x, cy)] = grid.index(q, rows[q]);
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
  if (o.x() < 0) return kInf;
  return grid_.resolution() * std::hypot(double(o.x() - cx), double(o.y() - cy));
}

DistanceField::SquareHit DistanceField::nearestSquare(const Vec2& p) const {
  SquareHit best;
  const CellIndex c = grid_.cellOf(p);
  if (!grid_.inBounds(c.x(), c.y())) return best;
  const Vec2 u = (p - grid_.origin()) / grid_.resolution();  // cell units
  const int w = grid_.width();

  double best_d2 = kInf;
  auto consider = [&](int ox, int oy) { considerSquare(grid_, u, ox, oy, best_d2, best); };

  // An upper bound first: the nearest centres stored at the cell and around it.
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (!grid_.inBounds(c.x() + dx, c.y() + dy)) continue;
      const int i = nearest_[grid_.index(c.x() + dx, c.y() + dy)];
      if (i >= 0) consider(i % w, i / w);
    }
  }
  if (!best.found) return best;  // no obstacle in the grid

  // Then every column whose horizontal gap alone is below the best.
  auto scanColumn = [&](int ox) {
    const int i = grid_.index(ox, c.y());
    if (above_[i] >= 0) consider(ox, above_[i]);
    if (below_[i] >= 0) consider(ox, below_[i]);
  };
  scanColumn(c.x());
  for (int k = 1;; ++k) {
    const double gap = k - 1 + std::min(u.x() - c.x(), c.x() + 1 - u.x());  // nearer side
    if (gap * gap >= best_d2) break;
    const int right = c.x() + k;
    const int left = c.x() - k;
    if (right >= w && left < 0) break;
    if (right < w && (right - u.x()) * (right - u.x()) < best_d2) scanColumn(right);
    if (left >= 0 && (u.x() - left - 1) * (u.x() - left - 1) < best_d2) scanColumn(left);
  }
  best.distance = std::sqrt(best_d2) * grid_.resolution();
  return best;
}

DistanceField::SquareHit DistanceField::nearestSquareAmong(const Vec2& p, const CellIndex* candidates,
                                                          int count) const {
  SquareHit best;
  if (count == 0) return best;
  const Vec2 u = (p - grid_.origin()) / grid_.resolution();
  double best_d2 = kInf;
  for (int i = 0; i < count; ++i) considerSquare(grid_, u, candidates[i].x(), candidates[i].y(), best_d2, best);
  best.distance = std::sqrt(best_d2) * grid_.resolution();
  return best;
}

bool DistanceField::inFreeCell(const Vec2& p) const {
  const CellIndex c = grid_.cellOf(p);
  return grid_.inBounds(c.x(), c.y()) && grid_.at(c.x(), c.y()) == Cell::Free;
}

double DistanceField::clearance(const Vec2& p) const {
  if (!inFreeCell(p)) return 0.0;
  const SquareHit hit = nearestSquare(p);
  return hit.found ? hit.distance : kInf;
}

bool DistanceField::clearanceProvedAtLeast(const Vec2& p, double c) const {
  if (!inFreeCell(p)) return false;
  const CellIndex cell = grid_.cellOf(p);
  // Every obstacle square is within half a diagonal of its centre, p within
  // half a diagonal of its cell's: clearance >= centre distance - diagonal.
  // The slack keeps rounding from deciding.
  const double bound = cellDistance(cell.x(), cell.y()) - std::sqrt(2.0) * grid_.resolution();
  return bound > c + 1e-9 * (1.0 + std::abs(c));
}

bool DistanceField::clearanceAtLeast(const Vec2& p, double c) const {
  return clearanceProvedAtLeast(p, c) || clearance(p) >= c;
}

Vec2 DistanceField::awayFromObstacle(const Vec2& p) const {
  if (!inFreeCell(p)) return Vec2::Zero();
  const SquareHit hit = nearestSquare(p);
  if (!hit.found || !(hit.distance > 0.0)) return Vec2::Zero();
  const Vec2 away = p - hit.closest;
  const double norm = away.norm();
  return norm > 0.0 ? Vec2(away / norm) : Vec2::Zero();
}

}  // namespace lookout::sim
