// Acceleration limits between intervals, from the measured twist, and to rest
// at the goal.

#include "lookout/planner/band/terms/acceleration_term.hpp"

#include <cmath>
#include <vector>

#include "lookout/planner/band/band_cache.hpp"
#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

const sim::FieldListOf<AccelerationTermConfig>& accelerationTermFields() {
  static const sim::FieldListOf<AccelerationTermConfig> list = [] {
    FieldListOf<AccelerationTermConfig> l("Accelerations within the robot's limits.");
    weightField(l, "linear and angular alike");
    l.number("margin", &AccelerationTermConfig::margin, between(0.0, 10.0)).unitIs("m/s^2, rad/s^2")
        .means("the penalty starts this far below the limit");
    return l;
  }();
  return list;
}

namespace {

// weight * excess^2 for |a| over the bound, and d cost / d a.
double penalty(double a, double bound, double weight, double& dc_da) {
  const double over = excessAbove(std::abs(a), bound);
  dc_da = 2.0 * weight * over * (a < 0.0 ? -1.0 : 1.0);
  return weight * over * over;
}

}  // namespace

double AccelerationTerm::compute(const PlanningScene& scene, const Band& band, const BandCache& cache,
                                 BandGradient& grad) const {
  const int intervals = band.size() - 1;
  if (intervals < 1) return 0.0;
  const double w = config_.weight;
  const double linear = scene.limits.max_linear_accel - config_.margin;
  const double angular = scene.limits.max_angular_accel - config_.margin;

  auto s = [&cache](int k) -> const SegmentVelocity& { return cache.segment(k); };
  // d cost / d v_k and d cost / d w_k, gathered, then pushed through each interval once.
  std::vector<double> dc_dv(intervals, 0.0);
  std::vector<double> dc_dw(intervals, 0.0);
  double cost = 0.0;
  double g = 0.0;

  // From the measured twist into the first interval: a = 2 (v_0 - v_start) / dt_0
  // (v_0 is the interval's mean speed: v_start + a dt_0 / 2 under a constant a).
  {
    const double dt = band.dts[0];
    const double a = 2.0 * (s(0).v - scene.start_twist.v) / dt;
    cost += penalty(a, linear, w, g);
    dc_dv[0] += 2.0 * g / dt;
    grad.dt[0] -= g * a / dt;
    const double alpha = 2.0 * (s(0).w - scene.start_twist.w) / dt;
    cost += penalty(alpha, angular, w, g);
    dc_dw[0] += 2.0 * g / dt;
    grad.dt[0] -= g * alpha / dt;
  }
  // Between intervals: a = (v_{k+1} - v_k) / T, T = (dt_k + dt_{k+1}) / 2.
  for (int k = 0; k + 1 < intervals; ++k) {
    const double T = 0.5 * (band.dts[k] + band.dts[k + 1]);
    const double a = (s(k + 1).v - s(k).v) / T;
    cost += penalty(a, linear, w, g);
    dc_dv[k + 1] += g / T;
    dc_dv[k] -= g / T;
    grad.dt[k] -= g * 0.5 * a / T;
    grad.dt[k + 1] -= g * 0.5 * a / T;
    const double alpha = (s(k + 1).w - s(k).w) / T;
    cost += penalty(alpha, angular, w, g);
    dc_dw[k + 1] += g / T;
    dc_dw[k] -= g / T;
    grad.dt[k] -= g * 0.5 * alpha / T;
    grad.dt[k + 1] -= g * 0.5 * alpha / T;
  }
  // Into rest at the goal: a = 2 (0 - v_last) / dt_last, likewise.
  if (scene.end_at_rest) {
    const int k = intervals - 1;
    const double dt = band.dts[k];
    const double a = -2.0 * s(k).v / dt;
    cost += penalty(a, linear, w, g);
    dc_dv[k] -= 2.0 * g / dt;
    grad.dt[k] -= g * a / dt;
    const double alpha = -2.0 * s(k).w / dt;
    cost += penalty(alpha, angular, w, g);
    dc_dw[k] -= 2.0 * g / dt;
    grad.dt[k] -= g * alpha / dt;
  }

  for (int k = 0; k < intervals; ++k) {
    if (dc_dv[k] != 0.0 || dc_dw[k] != 0.0) addSegmentGradient(grad, k, s(k), dc_dv[k], dc_dw[k]);
  }
  return cost;
}

}  // namespace lookout::planner
