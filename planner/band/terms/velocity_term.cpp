// Velocity limits on each interval.

#include "lookout/planner/band/terms/velocity_term.hpp"

#include <cmath>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<VelocityTermConfig>& velocityTermFields() {
  static const sim::FieldListOf<VelocityTermConfig> list = [] {
    FieldListOf<VelocityTermConfig> l("Speeds within the robot's limits.");
    weightField(l, "linear and angular alike");
    l.number("margin", &VelocityTermConfig::margin, between(0.0, 10.0)).unitIs("m/s, rad/s")
        .means("the penalty starts this far below the limit");
    return l;
  }();
  return list;
}

double VelocityTerm::compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                             BandGradient& grad) const {
  const double w = config_.weight;
  const double forward = scene.limits.max_forward - config_.margin;
  const double backward = scene.limits.max_backward - config_.margin;
  const double turn = scene.limits.max_turn - config_.margin;
  double cost = 0.0;
  for (int k = 0; k + 1 < band.size(); ++k) {
    const SegmentVelocity& s = cache.segment(k);
    const double over_forward = excessAbove(s.v, forward);
    const double over_backward = excessAbove(-s.v, backward);
    const double over_turn = excessAbove(std::abs(s.w), turn);
    cost += w * (over_forward * over_forward + over_backward * over_backward + over_turn * over_turn);
    const double dc_dv = 2.0 * w * (over_forward - over_backward);
    const double dc_dw = 2.0 * w * over_turn * (s.w < 0.0 ? -1.0 : 1.0);
    if (dc_dv != 0.0 || dc_dw != 0.0) addSegmentGradient(grad, k, s, dc_dv, dc_dw);
  }
  return cost;
}

}  // namespace lookout::planner
