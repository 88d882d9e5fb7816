#pragma once
// The static map as the global planner sees it: the grid inflated by the robot's
// radius, with a step-cost factor that rises near walls. Built once per map from
// the distance field, stored in flat per-cell arrays so that A* reads them in
// constant time.
//
// Why the threshold is a little above the radius: a cell is traversable when the
// clearance of its centre is at least sqrt(r^2 + res^2 / 2). For two points at
// most a diagonal step apart whose clearance both reach that value, every point
// of the segment between them has clearance >= r (the squared distance to a
// fixed point is convex along a segment: |PQ|^2 = (1-t)|AQ|^2 + t|BQ|^2 -
// t(1-t)|AB|^2 >= c^2 - |AB|^2 / 4). So the A* path and every shortcut checked
// at samples at most one cell apart keep the whole robot disc off the walls,
// not only the sampled points. The margin is below 2 mm for r = 0.34 m and a
// 5 cm grid.
//
// The grid's edge counts as a wall (OccupancyGrid::blocked says the same of
// cells outside it), so clearance here is min(distance field, distance to edge).
// A border cell's centre is res / 2 from the edge, below the safe clearance for
// any radius: border cells are never traversable, so the eight neighbours of a
// traversable cell are always inside the grid.

#include <cstdint>
#include <vector>

#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/geometry.hpp"
#include "lookout/sim/nearest_square_cache.hpp"

namespace lookout::planner {

using sim::Vec2;

struct InflationConfig {
  double robot_radius = 0.0;   // m, the robot's (sim::RobotDescription)
  double cost_distance = 1.0;  // m of clearance beyond which a step costs no extra
  double cost_weight = 2.0;    // extra cost factor at zero clearance
};

class InflatedGrid {
 public:
  // The field must outlive this object. The config is checked by its owner
  // (GlobalPlanner): a negative or non-finite parameter, or a grid without a
  // positive resolution, is a broken precondition (sim::ProgrammerError).
  InflatedGrid(const sim::DistanceField& field, const InflationConfig& config);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const sim::OccupancyGrid& grid() const { return field_->grid(); }
  int index(int cx, int cy) const { return cy * width_ + cx; }

  // Clearance a cell centre or a sample must have to count as safe (see top).
  double safeClearance() const { return safe_clearance_; }

  bool traversable(int cx, int cy) const {
    return cx >= 0 && cy >= 0 && cx < width_ && cy < height_ && traversable_[index(cx, cy)] != 0;
  }
  bool traversable(int index) const { return traversable_[index] != 0; }
  // 1 + cost_weight * max(0, cost_distance - clearance) / cost_distance for the
  // cell centre's clearance (estimated from the distance field, see the .cpp).
  double costFactor(int index) const { return cost_factor_[index]; }

  // Metres from p to the nearest wall or the grid's edge; 0 outside the grid.
  // With `walls` (bound to this grid's distance field) the wall is found
  // among the cell's kept candidates: the same answer, sooner for cells
  // looked up again.
  double clearance(const Vec2& p, sim::NearestSquareCache* walls = nullptr) const;
  double costFactorFor(double clearance) const;
  // clearance(p) >= c and costFactorFor(clearance(p)), the same answers, the
  // exact clearance searched only where the distance field's constant-time
  // bound cannot tell.
  bool clearanceAtLeast(const Vec2& p, double c) const;
  double costFactorAt(const Vec2& p, sim::NearestSquareCache* walls = nullptr) const;

  // True when every sample of a->b (a excluded, b included, spacing at most one
  // cell) has at least safeClearance(); then the whole segment beyond its first
  // sample keeps clearance >= robot_radius.
  bool segmentIsSafe(const Vec2& a, const Vec2& b) const;

  // Length of a->b weighted by the cost factor, integrated at the midpoints of
  // pieces at most one cell long. Comparable between any two segments.
  double segmentCost(const Vec2& a, const Vec2& b, sim::NearestSquareCache* walls = nullptr) const;

 private:
  double distanceToEdge(const Vec2& p) const;  // negative outside the grid

  const sim::DistanceField* field_;
  InflationConfig config_;
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.0;
  double safe_clearance_ = 0.0;
  std::vector<std::uint8_t> traversable_;
  std::vector<float> cost_factor_;
};

}  // namespace lookout::planner
