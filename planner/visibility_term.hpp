#pragma once
// CoHAN's visibility: stay in a human's field of view when close. For a
// moving human (facing its direction of motion) and the robot at distance n
// (centre to centre) and angle psi off the human's facing:
// c = max(cos(fov / 2) - cos psi, 0) * max(range - n, 0) / range,
// weight * c^2. Standing humans (facing unknown) cost nothing. Gradient by
// Eigen AutoDiff.

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"

namespace lookout::planner {

class VisibilityTerm : public CostTerm {
 public:
  explicit VisibilityTerm(const VisibilityTermConfig& config) : config_(config) {}
  const char* name() const override { return "visibility"; }
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const override;

 private:
  VisibilityTermConfig config_;
};

}  // namespace lookout::planner
