// Time: the band's duration.

#include "planner/time_term.hpp"

namespace lookout::planner {

double TimeTerm::evaluate(const PlanningScene&, const Band& band, BandGradient& grad) const {
  double total = 0.0;
  for (std::size_t k = 0; k < band.dts.size(); ++k) {
    total += band.dts[k];
    grad.dt[k] += config_.weight;
  }
  return config_.weight * total;
}

}  // namespace lookout::planner
