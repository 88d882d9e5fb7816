#pragma once
// An alternative to the paper's equation (6) for the invisible-human cost
// (config.formulation "stopping"), with no clock. For pose n, v_n the
// robot's speed into it and d the gap from its footprint to the hidden
// human's disc:
//
//   c = V (reaction_time + v_n / braking) / d
//
// the way a human stepping out at V covers while the robot reacts and brakes
// to rest, over the gap: above 1 the robot could not stop before such a
// human reached it. Penalised above stopping_threshold, weight (c - th)^2.
// At 0.7 m/s, braking 0.6 m/s^2 and threshold 1 it acts for d < 2.5 m.
//
// Why: the paper's cost falls with the pose's time from the start of the
// plan, and every cycle re-plans from zero, so making the poses near the
// human later always pays; with a threshold low enough to act at 2-2.5 m the
// robot stops short of the corner. Here slower and farther lower the cost,
// waiting does not: standing still costs V reaction_time / d, whenever.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/planner/band/terms/invisible_human_term.hpp"

namespace lookout::planner {

class InvisibleHumanStoppingTerm : public CostTerm {
 public:
  explicit InvisibleHumanStoppingTerm(const InvisibleHumanTermConfig& config) : config_(config) {}
  // The same share in the reports as the paper's form: it stands in its place.
  const char* name() const override { return "invisible_human"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  InvisibleHumanTermConfig config_;
};

}  // namespace lookout::planner
