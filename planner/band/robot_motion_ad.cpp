// AutoDiff seeds and the scatter back into the band's gradient.

#include "lookout/planner/band/robot_motion_ad.hpp"

namespace lookout::planner {

namespace {

Ad variable(double value, int index) { return Ad(value, AdDerivatives::Unit(index)); }

}  // namespace

RobotMotionAd robotMotionAt(const Band& band, int k) {
  RobotMotionAd m;
  m.pose = k;
  m.segment = k + 1 < band.size() ? k : k - 1;
  const Pose2& a = band.poses[m.segment];
  const Pose2& b = band.poses[m.segment + 1];
  const AdVec2 pa(variable(a.x, 0), variable(a.y, 1));
  const AdVec2 pb(variable(b.x, 2), variable(b.y, 3));
  const Ad dt = variable(band.dts[m.segment], 4);
  m.t = variable(band.times[k], 5);
  m.position = m.segment == k ? pa : pb;
  m.velocity = (pb - pa) / dt;
  return m;
}

void addAdGradient(const RobotMotionAd& m, const AdDerivatives& d, double scale, BandGradient& grad) {
  grad.x[m.segment] += scale * d(0);
  grad.y[m.segment] += scale * d(1);
  grad.x[m.segment + 1] += scale * d(2);
  grad.y[m.segment + 1] += scale * d(3);
  grad.dt[m.segment] += scale * d(4);
  grad.t[m.pose] += scale * d(5);
}

AdVec2 humanPositionAd(const HumanMotion::Sample& at_t, const Ad& t) {
  const Vec2& p = at_t.position;
  const Vec2& v = at_t.velocity;
  const Ad dt = t - t.value();
  return AdVec2(p.x() + v.x() * dt, p.y() + v.y() * dt);
}

}  // namespace lookout::planner
