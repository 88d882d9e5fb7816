// CoHAN's directional cost, by AutoDiff.

#include "planner/directional_term.hpp"

#include <algorithm>

#include "planner/robot_motion_ad.hpp"

namespace lookout::planner {

double DirectionalTerm::evaluate(const PlanningScene& scene, const Band& band,
                                 BandGradient& grad) const {
  if (band.size() < 2) return 0.0;
  double cost = 0.0;
  for (const HumanMotion& human : scene.humans) {
    for (int k = 1; k < band.size(); ++k) {
      const RobotMotionAd m = robotMotionAt(band, k);
      const Vec2 vh = human.velocity(m.t.value());
      const AdVec2 d = humanPositionAd(human, m.t) - m.position;  // robot to human
      Ad distance = sqrt(d.dot(d));
      if (distance.value() < config_.min_distance) distance = Ad(config_.min_distance);
      const AdVec2 relative(m.velocity.x() - vh.x(), m.velocity.y() - vh.y());
      Ad closing = relative.dot(d) / distance;
      if (closing.value() < 0.0) closing = Ad(0.0);
      const Ad vv = m.velocity.dot(m.velocity);
      const Ad speed = vv.value() > 1e-12 ? Ad(sqrt(vv)) : Ad(0.0);
      const Ad value = (closing + speed + 1.0) / distance;
      if (value.value() <= config_.threshold) continue;
      const Ad over = value - config_.threshold;
      cost += config_.weight * over.value() * over.value();
      addAdGradient(m, over.derivatives(), 2.0 * config_.weight * over.value(), grad);
    }
  }
  return cost;
}

}  // namespace lookout::planner
