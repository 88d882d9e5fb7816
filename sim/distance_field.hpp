#pragma once
// Exact Euclidean distance field over an occupancy grid (Felzenszwalb and
// Huttenlocher's two-pass transform, with the nearest obstacle cell kept per
// cell), built once per map, for constant-time clearance queries.

#include <vector>

#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::sim {

class DistanceField {
 public:
  DistanceField() = default;
  // Blocked cells (occupied or unknown) are the obstacles.
  explicit DistanceField(const OccupancyGrid& grid);

  // Metres from the centre of cell (cx, cy) to the centre of the nearest
  // obstacle cell; 0 on obstacles and outside the grid. Infinity when the grid
  // has no obstacle at all.
  double cellDistance(int cx, int cy) const;

  // p lies in a free cell of the grid (not in an obstacle or unknown cell,
  // not outside).
  bool inFreeCell(const Vec2& p) const;

  // Metres from point p to the nearest obstacle cell's square (its boundary);
  // 0 inside an obstacle cell or outside the grid, infinity with no obstacle.
  // Exact (not an approximation from cell centres); the cost grows with the
  // clearance in cells, a few dozen column lookups at a metre.
  double clearance(const Vec2& p) const;

  // clearance(p) >= c, the same answer, told in constant time where the
  // stored nearest obstacle proves it (the clearance is at least the cell's
  // centre distance less a cell diagonal); the exact search otherwise. For
  // tests along a line against a fixed clearance.
  bool clearanceAtLeast(const Vec2& p, double c) const;
  // Its constant-time part alone: true only where the bound proves
  // clearance(p) >= c; false says nothing.
  bool clearanceProvedAtLeast(const Vec2& p, double c) const;

  // The nearest obstacle cell to cell (cx, cy); (-1, -1) when there is none.
  CellIndex nearestObstacle(int cx, int cy) const;

  // Unit vector pointing away from the nearest obstacle at p (zero when p is
  // inside an obstacle or there is none). For wall repulsion.
  Vec2 awayFromObstacle(const Vec2& p) const;

  // The point of the obstacle squares nearest to p, with its distance (m).
  struct SquareHit {
    double distance = 0.0;
    Vec2 closest = Vec2::Zero();
    bool found = false;  // false outside the grid or with no obstacle
  };
  SquareHit nearestSquare(const Vec2& p) const;

  // The obstacle squares among which nearestSquare finds its answer for every
  // point of cell c, in the order it considers them (sim/square_candidates.cpp):
  // nearestSquareAmong(p, squareCandidates(cellOf(p))) equals nearestSquare(p)
  // bit for bit, for the price of the few candidates. For callers that look
  // up the same cell many times (the band's poses over one solve). Empty
  // outside the grid or with no obstacle. sim/nearest_square_cache.hpp keeps
  // them per cell.
  void squareCandidates(const CellIndex& c, std::vector<CellIndex>& out) const;
  SquareHit nearestSquareAmong(const Vec2& p, const CellIndex* candidates, int count) const;

  const OccupancyGrid& grid() const { return grid_; }

 private:
  OccupancyGrid grid_;
  std::vector<int> nearest_;  // index of the nearest obstacle cell, -1 if none
  std::vector<int> above_;    // per cell: nearest obstacle row >= cy in its column, -1 if none
  std::vector<int> below_;    // per cell: nearest obstacle row <= cy in its column, -1 if none
};

}  // namespace lookout::sim
