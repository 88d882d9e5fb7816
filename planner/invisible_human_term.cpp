// The paper's equation (6).

#include "planner/invisible_human_term.hpp"

#include <algorithm>

#include "planner/footprint_gap.hpp"

namespace lookout::planner {

double InvisibleHumanTerm::evaluate(const PlanningScene& scene, const Band& band,
                                    BandGradient& grad) const {
  if (!scene.invisible_humans_active) return 0.0;
  const InvisibleHumanTermConfig& c = config_;
  double cost = 0.0;
  for (const InvisibleHuman& human : scene.invisible_humans) {
    for (int k = 1; k < band.size(); ++k) {
      const FootprintGap gap =
          footprintGap(band.poses[k].position(), scene.robot_radius, human.position, human.radius, c.min_distance);
      const double d = gap.d;
      // The speed the human may still have at the pose's time.
      const double t = band.times[k];
      const bool reacting = t <= c.reaction_time;
      const double speed = reacting ? c.human_speed : std::max(c.human_speed - c.deceleration * t, 0.0);
      const double value = speed / d;
      const double over = excessAbove(value, c.threshold);
      if (over == 0.0) continue;
      cost += c.weight * over * over;
      const double dc_dvalue = 2.0 * c.weight * over;
      // d value / d d = -value / d; d d / d p from the gap (zero when clamped).
      const double dc_dd = dc_dvalue * (-value / d);
      grad.x[k] += dc_dd * gap.gradient.x();
      grad.y[k] += dc_dd * gap.gradient.y();
      // d value / d t = -a / d while the human is still decelerating.
      if (!reacting && speed > 0.0) grad.t[k] += dc_dvalue * (-c.deceleration / d);
    }
  }
  return cost;
}

}  // namespace lookout::planner
