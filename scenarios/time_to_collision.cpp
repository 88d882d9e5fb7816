#include "lookout/scenarios/time_to_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout::scenarios {

double timeToCollision(const sim::Vec2& a, const sim::Vec2& va, double ra, const sim::Vec2& b,
                       const sim::Vec2& vb, double rb) {
  // |d + u t| = R with d = b - a, u = vb - va: u.u t^2 + 2 d.u t + d.d - R^2 = 0.
  const sim::Vec2 d = b - a;
  const sim::Vec2 u = vb - va;
  const double reach = ra + rb;
  const double c = d.squaredNorm() - reach * reach;
  if (c <= 0.0) return 0.0;
  const double uu = u.squaredNorm();
  const double du = d.dot(u);
  const double never = std::numeric_limits<double>::infinity();
  if (du >= 0.0 || uu == 0.0) return never;  // not closing
  const double discriminant = du * du - uu * c;
  if (discriminant < 0.0) return never;  // the line of closing passes wide
  return (-du - std::sqrt(discriminant)) / uu;
}

double timeToCollision(const StepRecord& r, size_t human) {
  const sim::Vec2 robot_velocity = r.twist.v * sim::Vec2(std::cos(r.robot.yaw), std::sin(r.robot.yaw));
  const HumanRecord& h = r.humans[human];
  return timeToCollision(r.robot.position(), robot_velocity, r.robot_radius, h.position, h.velocity, h.radius);
}

double minTimeToCollision(const StepRecord& r) {
  double least = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < r.humans.size(); ++i) least = std::min(least, timeToCollision(r, i));
  return least;
}

}  // namespace lookout::scenarios
