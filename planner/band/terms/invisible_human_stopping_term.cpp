// The invisible-human cost on the robot's stopping way (see the header).

#include "lookout/planner/band/terms/invisible_human_stopping_term.hpp"

#include "lookout/planner/band/terms/footprint_gap.hpp"

namespace lookout::planner {

double InvisibleHumanStoppingTerm::compute(const PlanningScene& scene, const Band& band, const BandCache&,
                                           BandGradient& grad) const {
  if (!scene.invisible_humans_active) return 0.0;
  const InvisibleHumanTermConfig& c = config_;
  double cost = 0.0;
  for (const InvisibleHuman& human : scene.invisible_humans) {
    for (int k = 1; k < band.size(); ++k) {
      const FootprintGap gap =
          footprintGap(band.poses[k].position(), scene.robot_radius, human.position, human.radius, c.min_distance);
      // The speed into pose k: v = |p_k - p_{k-1}| / dt_{k-1}.
      const Vec2 step = band.poses[k].position() - band.poses[k - 1].position();
      const double length = step.norm();
      const double dt = band.dts[k - 1];
      const double v = length / dt;
      const double way = c.human_speed * (c.reaction_time + v / c.braking);
      const double value = way / gap.d;
      const double over = excessAbove(value, c.stopping_threshold);
      if (over == 0.0) continue;
      cost += c.weight * over * over;
      const double dc_dvalue = 2.0 * c.weight * over;
      // Through d: d value / d d = -value / d.
      const double dc_dd = dc_dvalue * (-value / gap.d);
      grad.x[k] += dc_dd * gap.gradient.x();
      grad.y[k] += dc_dd * gap.gradient.y();
      // Through v: d value / d v = V / (braking d); d v / d p_k = u / dt =
      // -d v / d p_{k-1}, u the step's direction; d v / d dt = -v / dt.
      const double dc_dv = dc_dvalue * c.human_speed / (c.braking * gap.d);
      if (length > 1e-12) {
        const Vec2 u = step / length;
        grad.x[k] += dc_dv * u.x() / dt;
        grad.y[k] += dc_dv * u.y() / dt;
        grad.x[k - 1] -= dc_dv * u.x() / dt;
        grad.y[k - 1] -= dc_dv * u.y() / dt;
      }
      grad.dt[k - 1] += dc_dv * (-v / dt);
    }
  }
  return cost;
}

}  // namespace lookout::planner
