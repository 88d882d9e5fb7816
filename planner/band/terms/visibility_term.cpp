// CoHAN's visibility cost, by AutoDiff (only where it is active).

#include "lookout/planner/band/terms/visibility_term.hpp"

#include <cmath>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/robot_motion_ad.hpp"
#include "lookout/planner/band/terms/human_reach.hpp"
#include "lookout/planner/band/terms/index_marks.hpp"
#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<VisibilityTermConfig>& visibilityTermFields() {
  static const sim::FieldListOf<VisibilityTermConfig> list = [] {
    FieldListOf<VisibilityTermConfig> l("CoHAN: stay in a human's field of view when close.");
    l.angle("fov_deg", &VisibilityTermConfig::fov, sim::aboveUpTo(0.0, 360.0)).unitIs("deg")
        .means("the human's whole field of view");
    l.number("range", &VisibilityTermConfig::range, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("centre to centre: farther, no cost");
    weightField(l, "of the visibility penalty");
    l.number("min_speed", &VisibilityTermConfig::min_speed, between(0.0, 10.0)).unitIs("m/s")
        .means("a slower human's facing is unknown: no cost");
    return l;
  }();
  return list;
}

double VisibilityTerm::compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                               BandGradient& grad) const {
  if (band.size() < 2) return 0.0;
  const double cos_half_fov = std::cos(0.5 * config_.fov);
  const BandReach& reach = cache.reach();
  double cost = 0.0;
  for (int h = 0; h < static_cast<int>(scene.humans.size()); ++h) {
    const HumanMotion& human = scene.humans[h];
    const std::optional<Vec2> facing = human.facing(config_.min_speed);
    if (!facing) continue;
    if (skip_out_of_reach_ && staysBeyond(reach, cache.humanExtent(h), config_.range)) continue;  // never within range
    // Per pose, without the square root: beyond the range (with a relative
    // slack far above the rounding) the test below skips the pose too.
    const double range_squared = config_.range * config_.range * (1.0 + 1e-9);
    const HumanMotion::Sample* samples = cache.humanSamples(h);
    const int poses = band.size();
    IndexMarks near(poses);
    if (skip_out_of_reach_) {
      markNotBeyond(cache.humanOffsets(h).squared, poses, range_squared, near);
    } else {
      for (int k = 1; k < poses; ++k) near.set(k);
    }
    near.forEach([&](int k) {
      // Plain doubles first: near enough, and out of view?
      const HumanMotion::Sample& s = samples[k];
      const Vec2 offset = band.poses[k].position() - s.position;
      const double n_value = offset.norm();
      if (n_value >= config_.range || n_value < 1e-9) return;
      if (facing->dot(offset) / n_value >= cos_half_fov) return;  // in view

      const RobotMotionAd& m = cache.robotMotion(k);
      const AdVec2 d = m.position - humanPositionAd(s, m.t);  // human to robot
      const Ad n = sqrt(d.dot(d));
      const Ad cos_psi = (facing->x() * d.x() + facing->y() * d.y()) / n;
      const Ad value = (cos_half_fov - cos_psi) * (config_.range - n) / config_.range;
      cost += config_.weight * value.value() * value.value();
      addAdGradient(m, value.derivatives(), 2.0 * config_.weight * value.value(), grad);
    });
  }
  return cost;
}

}  // namespace lookout::planner
