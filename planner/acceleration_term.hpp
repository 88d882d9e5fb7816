#pragma once
// Acceleration limits, linear and angular: between consecutive intervals
// (v_{k+1} - v_k) / ((dt_k + dt_{k+1}) / 2), from the robot's measured twist to
// the first interval (v_0 - v_start) / dt_0, and, when the band ends at the
// goal, from the last interval to rest. weight * (|a| - (limit - margin))^2 above.

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"

namespace lookout::planner {

class AccelerationTerm : public CostTerm {
 public:
  explicit AccelerationTerm(const AccelerationTermConfig& config) : config_(config) {}
  const char* name() const override { return "acceleration"; }
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const override;

 private:
  AccelerationTermConfig config_;
};

}  // namespace lookout::planner
