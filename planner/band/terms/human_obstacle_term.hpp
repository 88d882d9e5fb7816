#pragma once
// Visible humans as plain obstacles, where the lidar sees them now (the
// smb profile, the paper's Simple Move Base): no prediction, no time; the
// same two-level penalty as ObstacleTerm on the robot surface to human disc
// distance.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

// Visible humans as plain obstacles at their current position (smb).
struct HumanObstacleTermConfig {
  double min_distance = 0.1;  // m, robot surface to human disc
  double weight = 100.0;
  double inflation_distance = 0.4;
  double inflation_weight = 1.0;
};

// The `planner.teb.human_obstacle` keys.
const sim::FieldListOf<HumanObstacleTermConfig>& humanObstacleTermFields();

class HumanObstacleTerm : public CostTerm {
 public:
  explicit HumanObstacleTerm(const HumanObstacleTermConfig& config) : config_(config) {}
  const char* name() const override { return "human_obstacle"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  HumanObstacleTermConfig config_;
};

}  // namespace lookout::planner
