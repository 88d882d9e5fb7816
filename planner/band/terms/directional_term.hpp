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
  explicit DirectionalTerm(const DirectionalTermConfig& config) : config_(config) {}
  const char* name() const override { return "directional"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  DirectionalTermConfig config_;
};

}  // namespace lookout::planner
