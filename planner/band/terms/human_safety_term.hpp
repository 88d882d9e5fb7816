#pragma once
// CoHAN's safety distance: each pose against each visible human's predicted
// position at the pose's time t_k; d = |p_k - h(t_k)| - r_robot - r_human,
// weight * (min_distance - d)^2 below min_distance. Depends on t_k through the
// human's motion.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

// CoHAN: distance to each visible human's predicted pose at the pose's time.
struct HumanSafetyTermConfig {
  double min_distance = 0.6;  // m, robot surface to human disc
  double weight = 50.0;
};

// The `planner.teb.human_safety` keys.
const sim::FieldListOf<HumanSafetyTermConfig>& humanSafetyTermFields();

class HumanSafetyTerm : public CostTerm {
 public:
  // skip_out_of_reach false: every person and pose is evaluated, none
  // skipped by the reach bounds (for the test that the bounds change nothing).
  explicit HumanSafetyTerm(const HumanSafetyTermConfig& config, bool skip_out_of_reach = true)
      : config_(config), skip_out_of_reach_(skip_out_of_reach) {}
  const char* name() const override { return "human_safety"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  HumanSafetyTermConfig config_;
  bool skip_out_of_reach_;
};

}  // namespace lookout::planner
