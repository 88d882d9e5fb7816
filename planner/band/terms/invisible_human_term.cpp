// The paper's equation (6).

#include "lookout/planner/band/terms/invisible_human_term.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/planner/band/terms/footprint_gap.hpp"
#include "lookout/planner/band/terms/invisible_human_stopping_term.hpp"
#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::NameTable<InvisibleHumanFormulation>& formulationNames() {
  static const sim::NameTable<InvisibleHumanFormulation> table = {
      {InvisibleHumanFormulation::Paper, "paper"}, {InvisibleHumanFormulation::Stopping, "stopping"}};
  return table;
}

const sim::FieldListOf<InvisibleHumanTermConfig>& invisibleHumanTermFields() {
  static const sim::FieldListOf<InvisibleHumanTermConfig> list = [] {
    FieldListOf<InvisibleHumanTermConfig> l("The invisible-human cost: the paper's equation (6), or Lookout's "
                                            "stopping form.");
    l.choice("formulation", &InvisibleHumanTermConfig::formulation, formulationNames())
        .means("paper: equation (6); stopping: V (reaction_time + v_n / braking) / d, which does not reward "
               "postponing");
    l.number("braking", &InvisibleHumanTermConfig::braking, aboveUpTo(0.0, 20.0)).unitIs("m/s^2")
        .means("stopping: the robot's assumed braking; not the base limit (0.3): with threshold 1 it acts "
               "within 2.5 m at 0.7 m/s")
        .from(FieldSource::Measured, "corridor.yaml");
    l.number("stopping_threshold", &InvisibleHumanTermConfig::stopping_threshold, between(0.0, 1000.0))
        .means("stopping: penalised above this ratio of distances").from(FieldSource::Measured, "corridor.yaml");
    l.number("human_speed", &InvisibleHumanTermConfig::human_speed, aboveUpTo(0.0, 10.0)).unitIs("m/s")
        .means("V, the hidden human's assumed speed").from(FieldSource::ReferenceCode, "1.5; paper 1.3");
    l.number("deceleration", &InvisibleHumanTermConfig::deceleration, between(0.0, 20.0)).unitIs("m/s^2")
        .means("a, the hidden human's assumed deceleration")
        .from(FieldSource::ReferenceCode, "0.68; paper at most 2.94 (0.3 g)");
    l.number("reaction_time", &InvisibleHumanTermConfig::reaction_time, between(0.0, 60.0)).unitIs("s")
        .means("within it the cost is V / d").from(FieldSource::Paper);
    l.number("threshold", &InvisibleHumanTermConfig::threshold, between(0.0, 1000.0))
        .means("paper: penalised above this").from(FieldSource::ReferenceCode);
    weightField(l, "of the invisible-human penalty");
    l.number("min_distance", &InvisibleHumanTermConfig::min_distance, aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("d clamped from below");
    return l;
  }();
  return list;
}

std::unique_ptr<CostTerm> makeInvisibleHumanTerm(const InvisibleHumanTermConfig& config) {
  if (config.formulation == InvisibleHumanFormulation::Stopping) {
    return std::make_unique<InvisibleHumanStoppingTerm>(config);
  }
  return std::make_unique<InvisibleHumanTerm>(config);
}

double InvisibleHumanTerm::compute(const PlanningScene& scene, const Band& band, const BandCache&,
                                   BandGradient& grad) const {
  if (!scene.invisible_humans_active) return 0.0;
  const InvisibleHumanTermConfig& c = config_;
  double cost = 0.0;
  // The human's speed is at most V, so a pose whose gap is at least
  // V / threshold costs nothing: beyond that centre to centre (with a
  // relative slack far above the rounding) the square root is skipped.
  const double gap_free = c.threshold > 0.0 ? c.human_speed / c.threshold : HUGE_VAL;
  for (const InvisibleHuman& human : scene.invisible_humans) {
    const double reach = scene.robot_radius + human.radius + std::max(gap_free, c.min_distance);
    const double reach_squared = reach * reach * (1.0 + 1e-9);
    for (int k = 1; k < band.size(); ++k) {
      if (skip_out_of_reach_ && (band.poses[k].position() - human.position).squaredNorm() > reach_squared) {
        continue;
      }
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
