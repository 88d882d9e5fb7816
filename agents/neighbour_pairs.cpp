// The neighbour lists: one grid query per point, in index order, so that a
// counting sort of the (point, neighbour) pairs by point keeps each list in
// increasing order; then the mirrors, pairing each list's entries above its
// point with the other lists' entries below theirs, which come in the same
// (increasing) order.

#include "lookout/agents/neighbour_pairs.hpp"

namespace lookout::agents {

void NeighbourPairs::build(const std::vector<Vec2>& points, double radius, const NeighbourGrid& grid) {
  const int n = static_cast<int>(points.size());
  start_.assign(points.size() + 1, 0);
  found_.clear();
  for (int j = 0; j < n; ++j) {
    grid.withinAnyOrder(points[static_cast<std::size_t>(j)], radius, nearby_);
    for (const int i : nearby_) {
      if (i == j) continue;
      found_.emplace_back(i, j);
      ++start_[static_cast<std::size_t>(i) + 1];
    }
  }
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];

  // Point i's list, in the order the neighbours were queried (increasing).
  neighbour_.resize(found_.size());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (const auto& [i, j] : found_) neighbour_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(i)]++)] = j;

  // Point j's entries below j are the i < j that list j, met here in
  // increasing i: fill_ walks them from the start of j's list.
  mirror_.resize(found_.size());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (int i = 0; i < n; ++i) {
    for (int s = begin(i); s < end(i); ++s) {
      const int j = neighbour(s);
      if (j < i) continue;
      const int m = fill_[static_cast<std::size_t>(j)]++;
      mirror_[static_cast<std::size_t>(s)] = m;
      mirror_[static_cast<std::size_t>(m)] = s;
    }
  }
}

}  // namespace lookout::agents
