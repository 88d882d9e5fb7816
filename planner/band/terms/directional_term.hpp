#pragma once
// CoHAN's directional cost: c = (max((v_r - v_h) . d_rh / |d_rh|, 0) + |v_r| + 1) / |d_rh|,
// d_rh from the robot to the human's predicted position at the pose's time
// (the dot with the unit direction, as the CoHAN code divides by |d|^2),
// v_r the robot's velocity on the pose's interval; weight * (c - threshold)^2
// above the threshold. Gradient by Eigen AutoDiff.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

// CoHAN: (max((v_r - v_h) . d_rh / |d_rh|, 0) + |v_r| + 1) / |d_rh|, penalised above the threshold.
struct DirectionalTermConfig {
  double threshold = 1.0;  // 1/s
  double weight = 2.0;
  double min_distance = 0.1;  // m, |d_rh| clamped from below
};

// The `planner.teb.directional` keys.
const sim::FieldListOf<DirectionalTermConfig>& directionalTermFields();

class DirectionalTerm : public CostTerm {
 public:
  // skip_out_of_reach false: every person and pose is evaluated, none
  // skipped by the reach bounds (for the test that the bounds change nothing).
  explicit DirectionalTerm(const DirectionalTermConfig& config, bool skip_out_of_reach = true)
      : config_(config), skip_out_of_reach_(skip_out_of_reach) {}
  const char* name() const override { return "directional"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  DirectionalTermConfig config_;
  bool skip_out_of_reach_;
};

}  // namespace lookout::planner
