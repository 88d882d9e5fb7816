// Safety distance to the visible humans' predicted positions.

#include "lookout/planner/band/terms/human_safety_term.hpp"

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/term_fields.hpp"
#include "lookout/planner/band/terms/human_reach.hpp"

namespace lookout::planner {

const sim::FieldListOf<HumanSafetyTermConfig>& humanSafetyTermFields() {
  static const sim::FieldListOf<HumanSafetyTermConfig> list = [] {
    FieldListOf<HumanSafetyTermConfig> l("CoHAN: distance to each visible human's predicted pose.");
    l.number("min_distance", &HumanSafetyTermConfig::min_distance, between(0.0, 10.0)).unitIs("m")
        .means("penalised below this distance, robot surface to human disc").from(FieldSource::Paper);
    weightField(l, "of the safety penalty");
    return l;
  }();
  return list;
}

double HumanSafetyTerm::compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                                BandGradient& grad) const {
  const BandReach& reach = cache.reach();
  double cost = 0.0;
  for (int h = 0; h < static_cast<int>(scene.humans.size()); ++h) {
    const HumanMotion& human = scene.humans[h];
    // Penalised only within robot radius + human radius + min_distance, centre to centre.
    const double beyond = scene.robot_radius + human.radius() + config_.min_distance;
    if (skip_out_of_reach_ && staysBeyond(reach, cache.humanExtent(h), beyond)) continue;
    // Per pose, without the square root: farther than `beyond` (with a
    // relative slack far above the rounding) the shortfall is exactly zero.
    const double beyond_squared = beyond * beyond * (1.0 + 1e-9);
    const HumanMotion::Sample* samples = cache.humanSamples(h);
    const double* distance_squared = cache.humanOffsets(h).squared;
    const int poses = band.size();
    for (int k = 1; k < poses; ++k) {
      if (skip_out_of_reach_ && distance_squared[k] > beyond_squared) continue;
      const HumanMotion::Sample& s = samples[k];
      const Vec2 offset = band.poses[k].position() - s.position;
      const double centre = offset.norm();
      const double d = centre - scene.robot_radius - human.radius();
      const double short_by = excessAbove(config_.min_distance - d, 0.0);
      if (short_by == 0.0) continue;
      cost += config_.weight * short_by * short_by;
      if (centre < 1e-12) continue;
      // d cost / d d, with d d / d p = u and d d / d t = -u . v_h (u = offset / |offset|).
      const double dc_dd = -2.0 * config_.weight * short_by;
      const Vec2 u = offset / centre;
      grad.x[k] += dc_dd * u.x();
      grad.y[k] += dc_dd * u.y();
      grad.t[k] -= dc_dd * u.dot(s.velocity);
    }
  }
  return cost;
}

}  // namespace lookout::planner
