#pragma once
// Acceleration limits, linear and angular: between consecutive intervals
// (v_{k+1} - v_k) / ((dt_k + dt_{k+1}) / 2) (interval speeds are means, a
// half interval either side); from the robot's measured twist into the first
// interval 2 (v_0 - v_start) / dt_0 (the mean of a ramp from v_start is
// v_start + a dt_0 / 2), and, when the band ends at the goal, into rest,
// -2 v_last / dt_last. weight * (|a| - (limit - margin))^2 above.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

struct AccelerationTermConfig {
  double weight = 50.0;
  double margin = 0.01;  // m/s^2 (rad/s^2) below the limit
};

// The `planner.teb.acceleration` keys.
const sim::FieldListOf<AccelerationTermConfig>& accelerationTermFields();

class AccelerationTerm : public CostTerm {
 public:
  explicit AccelerationTerm(const AccelerationTermConfig& config) : config_(config) {}
  const char* name() const override { return "acceleration"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  AccelerationTermConfig config_;
};

}  // namespace lookout::planner
