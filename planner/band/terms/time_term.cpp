// Time: the band's duration.

#include "lookout/planner/band/terms/time_term.hpp"

#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<TimeTermConfig>& timeTermFields() {
  static const sim::FieldListOf<TimeTermConfig> list = [] {
    FieldListOf<TimeTermConfig> l("The band's total time.");
    weightField(l, "per second of the band's total time");
    return l;
  }();
  return list;
}

double TimeTerm::compute(const PlanningScene&, const Band& band, const BandCache&,
                         BandGradient& grad) const {
  double total = 0.0;
  for (std::size_t k = 0; k < band.dts.size(); ++k) {
    total += band.dts[k];
    grad.dt[k] += config_.weight;
  }
  return config_.weight * total;
}

}  // namespace lookout::planner
