#pragma once
// Clearance from the static map: d = distance-field clearance at the pose -
// robot radius; weight * (min_distance - d)^2 below min_distance plus
// inflation_weight * (inflation_distance - d)^2 below inflation_distance. The
// gradient of the clearance is the unit vector from the nearest obstacle point
// (DistanceField::nearestSquare) to the pose; zero inside an obstacle cell.

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"

namespace lookout::planner {

class ObstacleTerm : public CostTerm {
 public:
  explicit ObstacleTerm(const ObstacleTermConfig& config) : config_(config) {}
  const char* name() const override { return "obstacle"; }
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const override;

 private:
  ObstacleTermConfig config_;
};

}  // namespace lookout::planner
