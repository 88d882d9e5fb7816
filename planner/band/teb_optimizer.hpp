#pragma once
// The band's solve: the free poses (all but the first; of the last only its
// heading) and every interval are NLopt's variables, the cost is the sum of
// the terms, each interval bounded to [dt_min, dt_max]. Iterations are
// bounded by max_evaluations (and optionally wall time) per solve; the best
// point met is kept, so that an early stop or a roundoff-limited end still
// returns it.
//
// Why L-BFGS (LD_LBFGS, vector storage 10): in bench/planner_teb_bench.cpp
// ("Algorithms", ~33 poses, 3 visible and 4 invisible humans, same budget)
// it ends the cycles at a mean cost of 45, against 84-86 for MMA, CCSAQ and
// VAR2, 103 for the truncated Newton and 4500 for SLSQP; MMA and CCSAQ are
// cheaper per cycle (0.8-0.9 ms against 1.3 ms median) but stop at twice the
// cost. Storage 3 or 5 is a little faster and a little worse, 20 no better.

#include <string>
#include <vector>

#include "lookout/planner/band/terms/cost_term.hpp"
#include "lookout/planner/band/teb_config.hpp"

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
  // An unknown algorithm name (a config that skipped validateTebConfig) is a
  // programmer's error (sim::ProgrammerError).
  TebOptimizer(const OptimizerConfig& config, CostTerms terms);

  // Improves `band` in place (its times refreshed), each interval within
  // [dt_min, dt_max]. On failure the band is left as the best finite point
  // met, or unchanged.
  OptimizerResult optimize(const PlanningScene& scene, double dt_min, double dt_max, Band& band) const;

  // The total cost and its gradient with respect to every pose and interval
  // (time dependencies folded into the intervals); per-term costs if asked.
  double evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad,
                  std::vector<TermCost>* costs = nullptr) const;
  // The same, with `cache` as the workspace (reset for this band here), so
  // that repeated evaluations reuse its buffers.
  double evaluate(const PlanningScene& scene, const Band& band, BandCache& cache, BandGradient& grad,
                  std::vector<TermCost>* costs = nullptr) const;

  const CostTerms& terms() const { return terms_; }

 private:
  OptimizerConfig config_;
  CostTerms terms_;
  int algorithm_;  // nlopt::algorithm
};

}  // namespace lookout::planner
