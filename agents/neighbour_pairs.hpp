#pragma once
// Every pair of points within one radius, listed once, at its lower index:
// point i's list holds its neighbours j > i in increasing order, built from a
// NeighbourGrid without sorting (the points are queried in index order, and
// each finds its place at the end of its lower neighbours' lists). Walked
// with i increasing, the lists give every pair in lexicographic order.

#include <utility>
#include <vector>

#include "lookout/agents/neighbour_grid.hpp"

namespace lookout::agents {

class NeighbourPairs {
 public:
  // `grid` built over `points`; radius >= 0 (distance <= radius pairs).
  void build(const std::vector<Vec2>& points, double radius, const NeighbourGrid& grid);

  // The slots [begin(i), end(i)) hold point i's neighbours above i.
  int begin(int i) const { return start_[static_cast<std::size_t>(i)]; }
  int end(int i) const { return start_[static_cast<std::size_t>(i) + 1]; }
  int neighbour(int slot) const { return neighbour_[static_cast<std::size_t>(slot)]; }
  int slots() const { return static_cast<int>(neighbour_.size()); }

 private:
  std::vector<int> start_;     // per point: first slot (size points + 1)
  std::vector<int> neighbour_;
  std::vector<std::pair<int, int>> found_;  // (lower point, higher point), the higher increasing
  std::vector<int> fill_;      // build's next slot per point
  std::vector<int> nearby_;    // one query's answer
};

}  // namespace lookout::agents
