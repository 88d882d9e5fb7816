#pragma once
// Exact ray casting on the occupancy grid, fast enough for a 1081-ray scan
// every control step.
//
// Exact: a ray is followed cell by cell (Amanatides and Woo's traversal), so
// every cell it touches is visited, a one-cell wall never leaks (diagonal
// walls included: a ray through a lattice corner checks both side cells), and
// the answer is where the ray enters the first blocked cell. Blocked means
// occupied, unknown or outside the grid.
//
// Fast: built once per map, a "free span" per cell (the Chebyshev distance, in
// cells, to the nearest blocked cell) says how far a ray can jump through open
// space without missing anything; the traversal resumes near walls. The jump
// is provably safe, so the result equals the plain traversal's
// (castCellByCell), which the tests hold it against.

#include <cstdint>
#include <vector>

#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::perception {

using sim::Vec2;

class GridRayCaster {
 public:
  GridRayCaster() = default;
  explicit GridRayCaster(const sim::OccupancyGrid& grid);

  // Metres along `direction` (a unit vector) from `from` to where the ray
  // enters the first blocked cell, or max_range when none is met before it.
  // 0 when `from` is itself in a blocked cell or outside the grid.
  double cast(const Vec2& from, const Vec2& direction, double max_range) const;

  // The same answer by the plain traversal, one cell at a time (no jumps):
  // the reference that cast() is tested against.
  double castCellByCell(const Vec2& from, const Vec2& direction, double max_range) const;

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Vec2& origin() const { return origin_; }
  bool blocked(int cx, int cy) const { return freeSpan(cx, cy) == 0; }
  // Chebyshev distance in cells from (cx, cy) to the nearest blocked cell,
  // capped at 255; 0 on blocked cells and outside the grid. Exposed for tests.
  int freeSpan(int cx, int cy) const {
    if (cx < -1 || cy < -1 || cx > width_ || cy > height_) return 0;
    return span_[paddedIndex(cx, cy)];
  }

 private:
  template <bool kJump>
  double traverse(const Vec2& from, const Vec2& direction, double max_range) const;
  // The spans are stored with a one-cell border of blocked cells around the
  // grid, so that the traversal can step off the grid without bounds checks.
  std::size_t paddedIndex(int cx, int cy) const {
    return static_cast<std::size_t>(cy + 1) * static_cast<std::size_t>(width_ + 2) + static_cast<std::size_t>(cx + 1);
  }

  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  double inv_resolution_ = 1.0;  // 1 / resolution_, divided once rather than per ray
  Vec2 origin_ = Vec2::Zero();
  std::vector<std::uint8_t> span_;  // (width + 2) x (height + 2), border 0
};

}  // namespace lookout::perception
