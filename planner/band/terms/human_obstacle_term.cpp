// Visible humans as static obstacles at their current position.

#include "lookout/planner/band/terms/human_obstacle_term.hpp"

#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<HumanObstacleTermConfig>& humanObstacleTermFields() {
  static const sim::FieldListOf<HumanObstacleTermConfig> list = [] {
    FieldListOf<HumanObstacleTermConfig> l("Visible humans as plain obstacles at their current position (smb).");
    clearanceFields(l, "human disc");
    return l;
  }();
  return list;
}

double HumanObstacleTerm::compute(const PlanningScene& scene, const Band& band, const BandCache&,
                                  BandGradient& grad) const {
  double cost = 0.0;
  for (const HumanMotion& human : scene.humans) {
    const Vec2 h = human.position(0.0);
    for (int k = 1; k < band.size(); ++k) {
      const Vec2 offset = band.poses[k].position() - h;
      const double centre = offset.norm();
      const double d = centre - scene.robot_radius - human.radius();
      const double near = excessAbove(config_.min_distance - d, 0.0);
      const double inflated = excessAbove(config_.inflation_distance - d, 0.0);
      if (near == 0.0 && inflated == 0.0) continue;
      cost += config_.weight * near * near + config_.inflation_weight * inflated * inflated;
      if (centre < 1e-12) continue;
      const double dc_dd = -2.0 * (config_.weight * near + config_.inflation_weight * inflated);
      grad.x[k] += dc_dd * offset.x() / centre;
      grad.y[k] += dc_dd * offset.y() / centre;
    }
  }
  return cost;
}

}  // namespace lookout::planner
