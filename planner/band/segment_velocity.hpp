#pragma once
// The robot's twist on one interval of the band and its partial derivatives,
// shared by the velocity and acceleration terms.
//
// Forward speed v = (p_{k+1} - p_k) . u(m) / dt_k, u(m) the unit heading at the
// mean heading m = yaw_k + wrap(yaw_{k+1} - yaw_k) / 2 (on a circular arc the
// chord points along the mean heading, so v carries the driving direction);
// turn rate w = wrap(yaw_{k+1} - yaw_k) / dt_k.
#include "lookout/planner/band/terms/cost_term.hpp"

namespace lookout::planner {

struct SegmentVelocity {
  double v = 0.0;
  double w = 0.0;
  Vec2 dv_dp = Vec2::Zero();  // d v / d p_{k+1}; d v / d p_k is its negative
  double dv_dyaw = 0.0;       // d v / d yaw_k, equal to d v / d yaw_{k+1}
  double dv_ddt = 0.0;
  double dw_dyaw = 0.0;       // d w / d yaw_{k+1}; d w / d yaw_k is its negative
  double dw_ddt = 0.0;
};

SegmentVelocity segmentVelocity(const Band& band, int k);

// Adds dC/dv * dv/d(.) + dC/dw * dw/d(.) for interval k.
void addSegmentGradient(BandGradient& grad, int k, const SegmentVelocity& s, double dc_dv,
                        double dc_dw);

}  // namespace lookout::planner
