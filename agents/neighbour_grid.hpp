#pragma once
// A uniform grid of points for neighbour queries: every point within a radius
// of a query point, in increasing index order, so that a sum over them adds in
// the same order as a loop over all points would (results do not depend on
// the cell size). Rebuilt from scratch for each snapshot; O(N) to build and
// O(neighbours) per query at a fixed density.

#include <utility>
#include <vector>

#include "lookout/sim/geometry.hpp"

namespace lookout::agents {

using sim::Vec2;

class NeighbourGrid {
 public:
  // cell_size > 0, in m: a quarter of the queries' radius reads the fewest
  // points for the cells it visits (see Crowd::beforePhysics).
  void build(const std::vector<Vec2>& points, double cell_size);

  // Indices of the points within radius of p (distance <= radius), sorted.
  void within(const Vec2& p, double radius, std::vector<int>& out) const;
  // The same indices in no set order (grouped by cell): within without the sort.
  void withinAnyOrder(const Vec2& p, double radius, std::vector<int>& out) const;

 private:
  double cell_size_ = 1.0;
  Vec2 origin_ = Vec2::Zero();
  int width_ = 0;
  int height_ = 0;
  std::vector<int> cell_start_;  // per cell: first slot in order_ (size cells + 1)
  std::vector<int> order_;       // point indices grouped by cell, increasing within a cell
  std::vector<Vec2> sorted_;     // the points in the same order as order_
  std::vector<int> next_;        // build's fill position per cell, kept to reuse its memory
  mutable std::vector<std::pair<int, int>> rows_;  // a query's runs of points, one per row
};

}  // namespace lookout::agents
