#pragma once
// Velocity limits, linear (forwards and backwards) and angular, on every
// interval: weight * (excess over limit - margin)^2 for each. The limits are the
// scene's, so Pass Through's lower speed applies here.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

struct VelocityTermConfig {
  double weight = 100.0;  // linear and angular alike
  double margin = 0.01;   // m/s (rad/s): the penalty starts this far below the limit
};

// The `planner.teb.velocity` keys.
const sim::FieldListOf<VelocityTermConfig>& velocityTermFields();

class VelocityTerm : public CostTerm {
 public:
  explicit VelocityTerm(const VelocityTermConfig& config) : config_(config) {}
  const char* name() const override { return "velocity"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  VelocityTermConfig config_;
};

}  // namespace lookout::planner
