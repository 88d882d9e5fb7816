#pragma once
// Small hand-made grids for the planner tests, and a dense clearance check of
// a path. Cell (cx, cy) covers [cx * res, (cx + 1) * res) x [cy * res, (cy + 1) * res)
// with the origin at (0, 0).

#include <algorithm>
#include <limits>
#include <vector>

#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::planner::testing {

inline sim::OccupancyGrid freeGrid(int width, int height, double resolution) {
  return sim::OccupancyGrid(width, height, resolution, sim::Vec2::Zero(), sim::Cell::Free);
}

// Marks cells cx in [x0, x1], cy in [y0, y1] (inclusive) occupied.
inline void occupy(sim::OccupancyGrid& grid, int x0, int y0, int x1, int y1) {
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) grid.set(cx, cy, sim::Cell::Occupied);
  }
}

// The smallest distance-field clearance met along the polyline, sampled every
// `step` metres (much finer than a cell).
inline double minClearanceAlong(const std::vector<sim::Vec2>& points,
                                const sim::DistanceField& field, double step = 0.002) {
  double least = field.clearance(points.front());
  for (std::size_t i = 1; i < points.size(); ++i) {
    const sim::Vec2 a = points[i - 1];
    const sim::Vec2 b = points[i];
    const int pieces = std::max(1, static_cast<int>((b - a).norm() / step) + 1);
    for (int k = 1; k <= pieces; ++k) {
      least = std::min(least, field.clearance(a + (b - a) * (static_cast<double>(k) / pieces)));
    }
  }
  return least;
}

// The y of the polyline where it first crosses the vertical line x = at_x (NaN if never).
inline double yAtX(const std::vector<sim::Vec2>& points, double at_x) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const sim::Vec2 a = points[i - 1];
    const sim::Vec2 b = points[i];
    if ((a.x() - at_x) * (b.x() - at_x) <= 0.0 && a.x() != b.x()) {
      return a.y() + (b.y() - a.y()) * (at_x - a.x()) / (b.x() - a.x());
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace lookout::planner::testing
