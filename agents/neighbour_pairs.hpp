#pragma once
// Every point's neighbours within one radius, each list in increasing index
// order, built from a NeighbourGrid without sorting: the points are queried
// in index order and each finds its place at the end of its neighbours'
// lists. The relation is symmetric (a pair's squared distance is the same
// bits from either end), so each slot also knows its mirror, the slot of the
// same pair in the other point's list: a value worked out once for a pair
// can be left there for the other.

#include <utility>
#include <vector>

#include "lookout/agents/neighbour_grid.hpp"

namespace lookout::agents {

class NeighbourPairs {
 public:
  // `grid` built over `points`; radius >= 0 (distance <= radius pairs).
  void build(const std::vector<Vec2>& points, double radius, const NeighbourGrid& grid);

  // The slots [begin(i), end(i)) hold point i's neighbours (never i itself).
  int begin(int i) const { return start_[static_cast<std::size_t>(i)]; }
  int end(int i) const { return start_[static_cast<std::size_t>(i) + 1]; }
  int neighbour(int slot) const { return neighbour_[static_cast<std::size_t>(slot)]; }
  // The slot of the same pair in the neighbour's list.
  int mirror(int slot) const { return mirror_[static_cast<std::size_t>(slot)]; }
  int slots() const { return static_cast<int>(neighbour_.size()); }

 private:
  std::vector<int> start_;     // per point: first slot (size points + 1)
  std::vector<int> neighbour_;
  std::vector<int> mirror_;
  std::vector<std::pair<int, int>> found_;  // (point, neighbour), neighbours increasing
  std::vector<int> fill_;      // build's next slot per point
  std::vector<int> nearby_;    // one query's answer
};

}  // namespace lookout::agents
