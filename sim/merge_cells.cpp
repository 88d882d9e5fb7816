// Merging blocked cells into few rectangles for Box2D: one fixture per cell
// would make a floor plan tens of thousands of fixtures, and a disc sliding
// along a wall of tiny boxes catches on their inner corners.

#include "lookout/sim/merge_cells.hpp"

#include <vector>

namespace lookout::sim {

std::vector<CellRect> mergeBlockedCells(const OccupancyGrid& grid) {
  const int w = grid.width();
  const int h = grid.height();
  std::vector<CellRect> rects;
  std::vector<char> used(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  auto open = [&](int cx, int cy) {
    return cx >= 0 && cx < w && grid.at(cx, cy) != Cell::Free && !used[grid.index(cx, cy)];
  };
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      if (!open(cx, cy)) continue;
      // The maximal run along the row...
      int x1 = cx;
      while (open(x1 + 1, cy)) ++x1;
      // ...stacked upwards while the row above holds a run of exactly the same
      // extent (a wider run above is left whole for its own rectangle).
      int y1 = cy;
      while (y1 + 1 < h) {
        const int y = y1 + 1;
        bool same = !open(cx - 1, y) && !open(x1 + 1, y);
        for (int x = cx; same && x <= x1; ++x) same = open(x, y);
        if (!same) break;
        y1 = y;
      }
      for (int y = cy; y <= y1; ++y) {
        for (int x = cx; x <= x1; ++x) used[grid.index(x, y)] = 1;
      }
      rects.push_back({cx, cy, x1, y1});
    }
  }
  return rects;
}

}  // namespace lookout::sim
