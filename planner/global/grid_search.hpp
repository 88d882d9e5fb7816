#pragma once
// A* over the cells of an inflated grid (see global_planner.hpp for the step
// cost and the heuristic). Flat per-cell arrays and a binary heap with
// decrease-key; ties in f go to the deeper node (larger g), which keeps the
// search narrow in open space without losing optimality.
//
// Memory is kept between searches: a GridSearch allocates its per-cell nodes
// once, and each search bumps a generation counter instead of clearing them
// (a node whose stamp is not the current generation reads as unvisited). The
// search visits cells in the same order either way, so its results are the
// same.
//
// Memory is also what a first search costs most on a big map: each page of
// nodes it touches is a page fault (about 14 us on the 2-core VM, against
// 0.2 us to write the page once mapped). So the nodes are small (16 bytes and
// a parent byte per cell; f and g of the open cells live in the heap's
// entries, where the comparisons read them), and they are allocated zeroed by
// the system (calloc), so that pages of cells no search reaches, walls and the
// space outside the building, are never touched.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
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
  // A zero node (as calloc leaves it) is of generation 0: unvisited.
  struct Node {
    double g;
    std::int32_t slot;  // position in heap_; kNotOpen or kClosed when not on it
    std::uint32_t generation;
  };
  struct Open {
    double f;
    double g;
    int cell;
  };
  struct Free {
    void operator()(void* p) const { std::free(p); }
  };
  static constexpr std::int32_t kNotOpen = -1;
  static constexpr std::int32_t kClosed = -2;
  static constexpr std::uint8_t kNoParent = 8;  // parent_ of the start

  // The search from start to goal (kToGoal) or over everything start
  // reaches (goal -1); returns the cells expanded.
  template <bool kToGoal>
  int expand(const InflatedGrid& grid, int start, int goal);
  void beginSearch(const InflatedGrid& grid);
  Node& node(int cell);  // the cell's node, reset when it is from an older search
  template <bool kToGoal>
  void pushOrDecrease(const Open& entry);
  template <bool kToGoal>
  int pop();
  template <bool kToGoal>
  void siftUp(std::size_t slot, const Open& entry);
  template <bool kToGoal>
  void siftDown(std::size_t slot, const Open& entry);
  void place(std::size_t slot, const Open& entry);

  std::size_t cells_ = 0;
  int width_ = 0;
  std::unique_ptr<Node[], Free> nodes_;
  std::unique_ptr<std::uint8_t[], Free> parent_;  // index of the move from the parent, or kNoParent
  std::vector<Open> heap_;
  std::uint32_t generation_ = 0;
};

// One search with its own memory (tests, one-off plans).
GridSearchResult searchGrid(const InflatedGrid& grid, int start, int goal);

}  // namespace lookout::planner
