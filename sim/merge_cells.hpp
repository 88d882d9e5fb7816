#pragma once
// Merging blocked cells into few rectangles: the world's static walls are one
// Box2D fixture per rectangle, not per cell.

#include <vector>

#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::sim {

// Groups blocked cells into axis-aligned rectangles (greedy: maximal runs per
// row, then runs of equal extent stacked upwards). Returns cell rectangles as
// (cx0, cy0, cx1, cy1), inclusive. Exposed for tests.
struct CellRect {
  int x0, y0, x1, y1;
};
std::vector<CellRect> mergeBlockedCells(const OccupancyGrid& grid);

}  // namespace lookout::sim
