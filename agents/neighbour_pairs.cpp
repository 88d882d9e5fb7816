// The pair lists: one grid query per point j, in index order, keeping the
// points i < j it finds; a counting sort of those (i, j) by i then leaves
// each list in increasing j, the order the queries came in.

#include "lookout/agents/neighbour_pairs.hpp"

namespace lookout::agents {

void NeighbourPairs::build(const std::vector<Vec2>& points, double radius, const NeighbourGrid& grid) {
  const int n = static_cast<int>(points.size());
  start_.assign(points.size() + 1, 0);
  found_.clear();
  for (int j = 0; j < n; ++j) {
    grid.withinAnyOrder(points[static_cast<std::size_t>(j)], radius, nearby_);
    for (const int i : nearby_) {
      if (i >= j) continue;
      found_.emplace_back(i, j);
      ++start_[static_cast<std::size_t>(i) + 1];
    }
  }
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];

  neighbour_.resize(found_.size());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (const auto& [i, j] : found_) neighbour_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(i)]++)] = j;
}

}  // namespace lookout::agents
