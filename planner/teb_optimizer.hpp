#pragma once
// The band's solve: the free poses (all but the first; of the last only its
// heading) and every interval are NLopt's variables, the cost is the sum of
// the terms, each interval bounded to [dt_min, dt_max]. NLopt's L-BFGS (with
// set_vector_storage) is the default: on this problem it reached the lowest
// cost per millisecond of the gradient methods NLopt offers (measured in
// bench/planner_teb_bench.cpp: "Algorithms"). Iterations are bounded by
// max_evaluations (and optionally wall time) per cycle; the best point met is
// kept, so that an early stop or a roundoff-limited end still returns it.

#include <string>
#include <vector>

#include "planner/cost_terms.hpp"

namespace lookout::planner {

struct OptimizerResult {
  bool ok = false;           // a finite solution, no solver error
  double initial_cost = 0.0;
  double cost = 0.0;
  int evaluations = 0;
  std::string status;        // NLopt's result, or what went wrong
  std::vector<TermCost> costs;  // per term, at the solution
};

class TebOptimizer {
 public:
  // Throws std::invalid_argument for an unknown algorithm name.
  TebOptimizer(const OptimizerConfig& config, CostTerms terms);

  // Improves `band` in place (its times refreshed), each interval within
  // [dt_min, dt_max]. On failure the band is left as the best finite point
  // met, or unchanged.
  OptimizerResult optimize(const PlanningScene& scene, double dt_min, double dt_max, Band& band) const;

  // The total cost and its gradient with respect to every pose and interval
  // (time dependencies folded into the intervals); per-term costs if asked.
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad,
                  std::vector<TermCost>* costs = nullptr) const;

  const CostTerms& terms() const { return terms_; }

 private:
  OptimizerConfig config_;
  CostTerms terms_;
  int algorithm_;  // nlopt::algorithm
};

}  // namespace lookout::planner
