// The occupancy grid's coordinate mapping: cell (cx, cy) covers
// [origin + (cx, cy) * res, origin + (cx + 1, cy + 1) * res).

#include "lookout/sim/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::sim {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Vec2 origin, Cell fill)
    : width_(std::max(width, 0)),
      height_(std::max(height, 0)),
      resolution_(resolution),
      origin_(std::move(origin)),
      cells_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), fill) {}

namespace {

// floor(v) as an int, saturated so that far-away or non-finite points give an
// out-of-bounds index instead of undefined behaviour.
int floorToIndex(double v) {
  if (!std::isfinite(v)) return v > 0.0 ? 1 << 30 : -(1 << 30);
  return static_cast<int>(std::clamp(std::floor(v), -1073741824.0, 1073741824.0));
}

}  // namespace

CellIndex OccupancyGrid::cellOf(const Vec2& p) const {
  return {floorToIndex((p.x() - origin_.x()) / resolution_),
          floorToIndex((p.y() - origin_.y()) / resolution_)};
}

Vec2 OccupancyGrid::cellCenter(int cx, int cy) const {
  return origin_ + Vec2((cx + 0.5) * resolution_, (cy + 0.5) * resolution_);
}

bool OccupancyGrid::contains(const Vec2& p) const {
  const CellIndex c = cellOf(p);
  return inBounds(c.x(), c.y());
}

bool OccupancyGrid::blockedAt(const Vec2& p) const {
  const CellIndex c = cellOf(p);
  return blocked(c.x(), c.y());
}

}  // namespace lookout::sim
