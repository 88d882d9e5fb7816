#pragma once
// The time term: weight * (sum of the intervals), the band's duration. The
// pull towards the goal that every other term trades against.

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

struct TimeTermConfig {
  double weight = 1.0;  // per second of the band's total time (sum of dt)
};

// The `planner.teb.time` keys.
const sim::FieldListOf<TimeTermConfig>& timeTermFields();

class TimeTerm : public CostTerm {
 public:
  explicit TimeTerm(const TimeTermConfig& config) : config_(config) {}
  const char* name() const override { return "time"; }

 private:
  double compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                 BandGradient& grad) const override;

  TimeTermConfig config_;
};

}  // namespace lookout::planner
