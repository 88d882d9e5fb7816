#pragma once
// CoHAN's time to collision: from each pose, at the robot's velocity on its
// interval and the human's predicted position and velocity at the pose's time,
// the time tau until the two discs (radii plus margin) touch. Penalised when
// tau < threshold: weight * ((threshold - tau) * (1 - b^2 / R^2))^2, b the miss
// distance of the relative motion, R the radii's sum: the factor (1 - b^2/R^2)
// takes the cost to zero as the course becomes a graze, so the cost is
// continuous where a collision course appears. Gradient by Eigen AutoDiff.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

// CoHAN: time to collision with each visible human, penalised below the threshold.
struct TimeToCollisionTermConfig {
  double threshold = 5.0;  // s
  double margin = 0.0;     // m added to the sum of the radii
  double weight = 2.0;
};

// The `planner.teb.time_to_collision` keys.
const sim::FieldListOf<TimeToCollisionTermConfig>& timeToCollisionTermFields();

class TimeToCollisionTerm : public CostTerm {
 public:
  explicit TimeToCollisionTerm(const TimeToCollisionTermConfig& config) : config_(config) {}
  const char* name() const override { return "time_to_collision"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  TimeToCollisionTermConfig config_;
};

}  // namespace lookout::planner
