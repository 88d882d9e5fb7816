#pragma once
// CoHAN's visibility: stay in a human's field of view when close. For a
// moving human (facing its direction of motion) and the robot at distance n
// (centre to centre) and angle psi off the human's facing:
// c = max(cos(fov / 2) - cos psi, 0) * max(range - n, 0) / range,
// weight * c^2. Standing humans (facing unknown) cost nothing. Gradient by
// Eigen AutoDiff.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

// CoHAN: stay in a human's field of view when close.
struct VisibilityTermConfig {
  double fov = 180.0 * sim::kPi / 180.0;  // rad, the human's whole field of view
  double range = 2.5;                     // m, centre to centre: farther, no cost
  double weight = 1.0;
  double min_speed = 0.1;                 // m/s: a slower human's facing is unknown: no cost
};

// The `planner.teb.visibility` keys.
const sim::FieldListOf<VisibilityTermConfig>& visibilityTermFields();

class VisibilityTerm : public CostTerm {
 public:
  // skip_out_of_reach false: every person and pose is evaluated, none
  // skipped by the reach bounds (for the test that the bounds change nothing).
  explicit VisibilityTerm(const VisibilityTermConfig& config, bool skip_out_of_reach = true)
      : config_(config), skip_out_of_reach_(skip_out_of_reach) {}
  const char* name() const override { return "visibility"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  VisibilityTermConfig config_;
  bool skip_out_of_reach_;
};

}  // namespace lookout::planner
