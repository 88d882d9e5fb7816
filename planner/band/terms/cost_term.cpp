// The gradient buffer; a term's evaluation without a cache.

#include "lookout/planner/band/terms/cost_term.hpp"

#include "lookout/planner/band/band_cache.hpp"

namespace lookout::planner {

void BandGradient::reset(int poses) {
  const std::size_t n = static_cast<std::size_t>(poses);
  x.assign(n, 0.0);
  y.assign(n, 0.0);
  yaw.assign(n, 0.0);
  t.assign(n, 0.0);
  dt.assign(n > 0 ? n - 1 : 0, 0.0);
}

double CostTerm::evaluate(const PlanningScene& scene, const Band& band, BandGradient& grad) const {
  const BandCache cache(scene, band);
  return compute(scene, band, cache, grad);
}

}  // namespace lookout::planner
