#pragma once
// Visible humans as plain obstacles, where the lidar sees them now (the
// smb profile, the paper's Simple Move Base): no prediction, no time; the
// same two-level penalty as ObstacleTerm on the robot surface to human disc
// distance.

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"

namespace lookout::planner {

class HumanObstacleTerm : public CostTerm {
 public:
  explicit HumanObstacleTerm(const HumanObstacleTermConfig& config) : config_(config) {}
  const char* name() const override { return "human_obstacle"; }
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const override;

 private:
  HumanObstacleTermConfig config_;
};

}  // namespace lookout::planner
