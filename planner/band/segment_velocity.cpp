// Interval twist and its derivatives, by hand.

#include "lookout/planner/band/segment_velocity.hpp"

#include <cmath>

namespace lookout::planner {

SegmentVelocity segmentVelocity(const Band& band, int k) {
  const Pose2& a = band.poses[k];
  const Pose2& b = band.poses[k + 1];
  const double dt = band.dts[k];
  const double turn = sim::wrapAngle(b.yaw - a.yaw);
  const double mean = a.yaw + 0.5 * turn;
  const Vec2 u(std::cos(mean), std::sin(mean));
  const Vec2 u_perp(-u.y(), u.x());
  const Vec2 d = b.position() - a.position();

  SegmentVelocity s;
  s.v = d.dot(u) / dt;
  s.w = turn / dt;
  s.dv_dp = u / dt;
  s.dv_dyaw = 0.5 * d.dot(u_perp) / dt;  // d u / d mean = u_perp, d mean / d yaw = 1/2
  s.dv_ddt = -s.v / dt;
  s.dw_dyaw = 1.0 / dt;
  s.dw_ddt = -s.w / dt;
  return s;
}

void addSegmentGradient(BandGradient& grad, int k, const SegmentVelocity& s, double dc_dv,
                        double dc_dw) {
  grad.x[k] -= dc_dv * s.dv_dp.x();
  grad.y[k] -= dc_dv * s.dv_dp.y();
  grad.x[k + 1] += dc_dv * s.dv_dp.x();
  grad.y[k + 1] += dc_dv * s.dv_dp.y();
  grad.yaw[k] += dc_dv * s.dv_dyaw - dc_dw * s.dw_dyaw;
  grad.yaw[k + 1] += dc_dv * s.dv_dyaw + dc_dw * s.dw_dyaw;
  grad.dt[k] += dc_dv * s.dv_ddt + dc_dw * s.dw_ddt;
}

}  // namespace lookout::planner
