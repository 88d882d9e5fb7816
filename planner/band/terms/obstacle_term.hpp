#pragma once
// Clearance from the static map: d = distance-field clearance at the pose -
// robot radius; weight * (min_distance - d)^2 below min_distance plus
// inflation_weight * (inflation_distance - d)^2 below inflation_distance. The
// gradient of the clearance is the unit vector from the nearest obstacle point
// (DistanceField::nearestSquare) to the pose; zero inside an obstacle cell.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

// Clearance from the static map (the distance field), robot surface to wall.
struct ObstacleTermConfig {
  double min_distance = 0.1;        // m
  double weight = 100.0;
  double inflation_distance = 0.4;  // m: a weaker penalty up to here
  double inflation_weight = 1.0;
};

// The `planner.teb.obstacle` keys.
const sim::FieldListOf<ObstacleTermConfig>& obstacleTermFields();

class ObstacleTerm : public CostTerm {
 public:
  explicit ObstacleTerm(const ObstacleTermConfig& config) : config_(config) {}
  const char* name() const override { return "obstacle"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  ObstacleTermConfig config_;
};

}  // namespace lookout::planner
