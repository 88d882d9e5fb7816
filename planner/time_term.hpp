#pragma once
// The time term: weight * (sum of the intervals), the band's duration. The
// pull towards the goal that every other term trades against.

#include "planner/cost_term.hpp"
#include "planner/teb_config.hpp"

namespace lookout::planner {

class TimeTerm : public CostTerm {
 public:
  explicit TimeTerm(const TimeTermConfig& config) : config_(config) {}
  const char* name() const override { return "time"; }
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const override;

 private:
  TimeTermConfig config_;
};

}  // namespace lookout::planner
