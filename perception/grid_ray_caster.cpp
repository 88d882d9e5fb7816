// Amanatides and Woo's traversal in cell units (the ray's parameter t counts
// cells travelled), with the free-span jump. Why a jump is safe: when the
// nearest blocked cell is k cells away in Chebyshev distance, every cell within
// k - 1 of the current one is free: a square of free cells reaching k - 1
// cells past each side of the current cell. The ray touches only those cells
// until it crosses that square's edge, which it does k - 1 cells past the
// current cell's next x boundary or next y boundary, whichever comes first; so
// it jumps there, and the traversal restarts in the cell it enters.
//
// Speed: one byte per cell (the span, 0 meaning blocked) is the only memory
// read per step; a border of blocked cells removes bounds checks; the cell
// step picks its axis with selects rather than branches.

#include "lookout/perception/grid_ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout::perception {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Jump only when it skips at least this many cells: shorter jumps cost more
// (a restart of the traversal) than the cell steps they save.
constexpr int kMinJumpSpan = 3;

}  // namespace

GridRayCaster::GridRayCaster(const sim::OccupancyGrid& grid)
    : width_(grid.width()),
      height_(grid.height()),
      resolution_(grid.resolution()),
      inv_resolution_(1.0 / grid.resolution()),
      origin_(grid.origin()) {
  const int w = width_ + 2;
  const int h = height_ + 2;
  std::vector<int> d(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  auto at = [&](int cx, int cy) -> int& { return d[paddedIndex(cx, cy)]; };
  // Free cells start at "far", blocked cells and the border at 0; two raster
  // passes of the 3 x 3 chessboard mask then give the exact Chebyshev
  // distance (Rosenfeld and Pfaltz).
  const int far = std::max(width_, height_) + 1;
  for (int cy = 0; cy < height_; ++cy) {
    for (int cx = 0; cx < width_; ++cx) at(cx, cy) = grid.blocked(cx, cy) ? 0 : far;
  }
  auto relax = [&](int cx, int cy, int nx, int ny) {
    int& here = at(cx, cy);
    here = std::min(here, at(nx, ny) + 1);
  };
  for (int cy = 0; cy < height_; ++cy) {
    for (int cx = 0; cx < width_; ++cx) {
      relax(cx, cy, cx - 1, cy);
      relax(cx, cy, cx - 1, cy - 1);
      relax(cx, cy, cx, cy - 1);
      relax(cx, cy, cx + 1, cy - 1);
    }
  }
  for (int cy = height_ - 1; cy >= 0; --cy) {
    for (int cx = width_ - 1; cx >= 0; --cx) {
      relax(cx, cy, cx + 1, cy);
      relax(cx, cy, cx + 1, cy + 1);
      relax(cx, cy, cx, cy + 1);
      relax(cx, cy, cx - 1, cy + 1);
    }
  }
  span_.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) span_[i] = static_cast<std::uint8_t>(std::min(d[i], 255));
}

double GridRayCaster::cast(const Vec2& from, const Vec2& direction, double max_range) const {
  return traverse<true>(from, direction, max_range);
}

double GridRayCaster::castCellByCell(const Vec2& from, const Vec2& direction, double max_range) const {
  return traverse<false>(from, direction, max_range);
}

template <bool kJump>
double GridRayCaster::traverse(const Vec2& from, const Vec2& direction, double max_range) const {
  const double dx = direction.x();
  const double dy = direction.y();
  if (!(max_range > 0.0) || !std::isfinite(max_range) || !std::isfinite(dx) || !std::isfinite(dy) ||
      (dx == 0.0 && dy == 0.0) || span_.empty()) {
    return 0.0;
  }
  const double inv_res = inv_resolution_;
  const double ux = (from.x() - origin_.x()) * inv_res;  // start, in cell units
  const double uy = (from.y() - origin_.y()) * inv_res;
  if (!std::isfinite(ux) || !std::isfinite(uy)) return 0.0;
  const double t_end = max_range * inv_res;
  const std::ptrdiff_t row = width_ + 2;
  const std::ptrdiff_t step_x = dx > 0.0 ? 1 : -1;
  const std::ptrdiff_t step_y = dy > 0.0 ? row : -row;
  const double delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kInfinity;  // t per cell along x
  const double delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kInfinity;
  const std::uint8_t* span = span_.data();

  double t = 0.0;           // where the ray entered the current cell
  std::ptrdiff_t cell = 0;  // index of the current cell in span_
  double next_x = kInfinity;  // t at the next x boundary
  double next_y = kInfinity;  // t at the next y boundary
  bool on_corner = false;     // the (re)start point is a lattice corner
  // (Re)starts the traversal at parameter t0; false when that point is outside
  // the grid. A point on a cell boundary belongs to the cell the ray moves into.
  auto start = [&](double t0) {
    const double px = ux + t0 * dx;
    const double py = uy + t0 * dy;
    if (!(px >= 0.0 && py >= 0.0 && px <= width_ && py <= height_)) return false;
    int cx = static_cast<int>(px);  // floor, px being >= 0
    int cy = static_cast<int>(py);
    on_corner = cx == px && cy == py && dx != 0.0 && dy != 0.0;
    if (dx < 0.0 && cx == px) --cx;
    if (dy < 0.0 && cy == py) --cy;
    cell = static_cast<std::ptrdiff_t>(paddedIndex(cx, cy));
    next_x = dx > 0.0 ? t0 + (cx + 1.0 - px) * delta_x : dx < 0.0 ? t0 + (px - cx) * delta_x : kInfinity;
    next_y = dy > 0.0 ? t0 + (cy + 1.0 - py) * delta_y : dy < 0.0 ? t0 + (py - cy) * delta_y : kInfinity;
    return true;
  };
  if (!start(0.0)) return 0.0;

  for (;;) {
    // The current cell: stop on a blocked one, jump across open space.
    const int here = span[cell];
    if (here == 0) return t * resolution_;
    if constexpr (kJump) {
      if (here >= kMinJumpSpan) {
        // To where the ray leaves the free square around this cell.
        const double reach = here - 1;
        t = std::min(next_x + reach * delta_x, next_y + reach * delta_y);
        if (t >= t_end) return max_range;
        if (!start(t)) return t * resolution_;
        // Leaving the square through its corner touches the two cells beside
        // the corner as well as the one ahead.
        if (on_corner && (span[cell - step_x] == 0 || span[cell - step_y] == 0)) return t * resolution_;
        continue;
      }
    }
    // Step into the next cell; through a lattice corner, the two side cells
    // are touched too.
    if (next_x != next_y) {
      const bool along_x = next_x < next_y;
      t = along_x ? next_x : next_y;
      if (t >= t_end) return max_range;
      cell += along_x ? step_x : step_y;
      next_x += along_x ? delta_x : 0.0;
      next_y += along_x ? 0.0 : delta_y;
    } else {
      t = next_x;
      if (t >= t_end) return max_range;
      if (span[cell + step_x] == 0 || span[cell + step_y] == 0) return t * resolution_;
      cell += step_x + step_y;
      next_x += delta_x;
      next_y += delta_y;
    }
  }
}

}  // namespace lookout::perception
