#pragma once
// A* over the cells of an inflated grid (see global_planner.hpp for the step
// cost and the heuristic). Flat per-cell arrays and a binary heap of cell
// indices with decrease-key; ties in f go to the deeper node (larger g), which
// keeps the search narrow in open space without losing optimality.
//
// Memory is kept between searches: a GridSearch allocates its per-cell nodes
// once, and each search bumps a generation counter instead of clearing them
// (a node whose stamp is not the current generation reads as unvisited). On
// a 481k-cell map, allocating and zeroing them at every plan cost about as
// much as the search itself (page faults, system time). The search visits
// cells in the same order either way, so its results are the same.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lookout/planner/global/inflated_grid.hpp"

namespace lookout::planner {

struct GridSearchResult {
  bool found = false;
  std::vector<int> cells;  // cell indices, start..goal
  double cost = 0.0;       // weighted length of the cell path, m
  int expanded = 0;        // cells taken off the heap
};

class GridSearch {
 public:
  // start and goal are cell indices of traversable cells of grid. The
  // nodes are (re)allocated when the grid's size differs from the last one's.
  GridSearchResult search(const InflatedGrid& grid, int start, int goal);

  // The distance-to-source field: Dijkstra from source over every cell it
  // reaches (the step cost is symmetric, so from the goal it is the cost to
  // go). Returns the cells expanded. Until the next search, pathTo reads it.
  int searchAll(const InflatedGrid& grid, int source);
  // From cell down the field to the source of the last searchAll: the cell
  // path cell..source and its cost; found = false when cell was not reached.
  GridSearchResult pathTo(int cell) const;

 private:
  struct Node {
    double g;
    double f;
    int parent;
    int slot;  // position in heap_, -1 when not open
    std::uint32_t generation;
    bool closed;
  };

  void beginSearch(std::size_t cells);
  Node& node(int cell);  // the cell's node, reset when it is from an older search
  bool before(int a, int b) const;
  void pushOrDecrease(int cell);
  int pop();
  void siftUp(int slot);
  void siftDown(int slot);
  void place(int slot, int cell);

  std::vector<Node> nodes_;
  std::vector<int> heap_;
  std::uint32_t generation_ = 0;
};

// One search with its own memory (tests, one-off plans).
GridSearchResult searchGrid(const InflatedGrid& grid, int start, int goal);

}  // namespace lookout::planner
