// Non-holonomic arc condition and forward driving.

#include "lookout/planner/band/terms/kinematics_term.hpp"

#include <cmath>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<KinematicsTermConfig>& kinematicsTermFields() {
  static const sim::FieldListOf<KinematicsTermConfig> list = [] {
    FieldListOf<KinematicsTermConfig> l("Non-holonomic kinematics: consecutive poses on a common arc.");
    weightField(l, "the arc condition (TEB's weight_kinematics_nh)");
    l.number("forward_drive_weight", &KinematicsTermConfig::forward_drive_weight, between(0.0, 1e6))
        .means("against driving backwards").from(FieldSource::ReferenceCode, "TEB's weight_kinematics_forward_drive");
    return l;
  }();
  return list;
}

double KinematicsTerm::compute(const PlanningScene&, const Band& band, const BandCache& cache,
                               BandGradient& grad) const {
  const double w = config_.weight;
  const double w_forward = config_.forward_drive_weight;
  double cost = 0.0;
  for (int k = 0; k + 1 < band.size(); ++k) {
    const Pose2& a = band.poses[k];
    const Pose2& b = band.poses[k + 1];
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double ca = cache.cosYaw(k), sa = cache.sinYaw(k);
    const double cb = cache.cosYaw(k + 1), sb = cache.sinYaw(k + 1);

    // The arc residual e = (ca + cb) dy - (sa + sb) dx.
    const double e = (ca + cb) * dy - (sa + sb) * dx;
    cost += w * e * e;
    const double g = 2.0 * w * e;
    grad.x[k] += g * (sa + sb);
    grad.x[k + 1] -= g * (sa + sb);
    grad.y[k] -= g * (ca + cb);
    grad.y[k + 1] += g * (ca + cb);
    grad.yaw[k] += g * (-sa * dy - ca * dx);
    grad.yaw[k + 1] += g * (-sb * dy - cb * dx);

    // Backwards: f = step . heading_a below zero.
    const double f = dx * ca + dy * sa;
    const double back = excessAbove(-f, 0.0);
    if (back > 0.0) {
      cost += w_forward * back * back;
      const double gf = -2.0 * w_forward * back;  // d cost / d f
      grad.x[k] -= gf * ca;
      grad.x[k + 1] += gf * ca;
      grad.y[k] -= gf * sa;
      grad.y[k + 1] += gf * sa;
      grad.yaw[k] += gf * (-dx * sa + dy * ca);
    }
  }
  return cost;
}

}  // namespace lookout::planner
