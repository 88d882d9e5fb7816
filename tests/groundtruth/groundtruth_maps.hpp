#pragma once
// Hand-made maps for the referee's tests: a 10 x 10 m free grid at 5 cm
// (origin (0, 0); off the grid counts as blocked) with boxes of wall cells.

#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::groundtruth::testing {

inline sim::OccupancyGrid openGrid() { return sim::OccupancyGrid(200, 200, 0.05, sim::Vec2::Zero()); }

// Marks the cells whose centres lie in [x0, x1] x [y0, y1] occupied.
inline void addBox(sim::OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      const sim::Vec2 c = grid.cellCenter(cx, cy);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) grid.set(cx, cy, sim::Cell::Occupied);
    }
  }
}

// The wall of most tests: x in [3, 3.2], y in [4, 6], seen from (1, 5)
// facing +x. Its front corners (3, 4) and (3, 6) are 2.236 m away at
// -26.57 and +26.57 degrees.
inline sim::OccupancyGrid wallAhead() {
  sim::OccupancyGrid grid = openGrid();
  addBox(grid, 3.0, 4.0, 3.2, 6.0);
  return grid;
}

}  // namespace lookout::groundtruth::testing
