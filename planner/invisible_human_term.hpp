#pragma once
// The invisible-human cost, the paper's equation (6), one term per pose and
// per invisible human: c = V / d while the pose's time from the start of the
// plan dt_n <= reaction time, else max(V - a dt_n, 0) / d; d from the robot's
// footprint to the human's disc, clamped to min_distance. Penalised above the
// threshold, weight * (c - threshold)^2 (the reference code). Off when the
// scene says so (Pass Through, Approaching Goal). Depends on dt_n, so the
// optimizer can also lower the cost by arriving later: the robot slows down.

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"

namespace lookout::planner {

class InvisibleHumanTerm : public CostTerm {
 public:
  explicit InvisibleHumanTerm(const InvisibleHumanTermConfig& config) : config_(config) {}
  const char* name() const override { return "invisible_human"; }
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const override;

 private:
  InvisibleHumanTermConfig config_;
};

}  // namespace lookout::planner
