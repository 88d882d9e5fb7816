#pragma once
// A* over the cells of an inflated grid (see global_planner.hpp for the step
// cost and the heuristic). Flat per-cell arrays and a binary heap of cell
// indices with decrease-key; ties in f go to the deeper node (larger g), which
// keeps the search narrow in open space without losing optimality.

#include <vector>

#include "planner/global/inflated_grid.hpp"

namespace lookout::planner {

struct GridSearchResult {
  bool found = false;
  std::vector<int> cells;  // cell indices, start..goal
  double cost = 0.0;       // weighted length of the cell path, m
  int expanded = 0;        // cells taken off the heap
};

// start and goal are cell indices of traversable cells.
GridSearchResult searchGrid(const InflatedGrid& grid, int start, int goal);

}  // namespace lookout::planner
