#pragma once
// The repulsion of discs on one human (social_force.hpp's discRepulsion),
// for the crowd's inner loop over neighbours: what depends on the human
// alone (its heading's length) is worked out once, the code is inline so
// that the loop holds no calls but exp, and the exp term (closeness) can be
// worked out once for a pair and used by both. discRepulsion,
// anisotropicWeight and ellipseSemiMinor are built from the same functions
// below, so every path gives the same bits.

#include <algorithm>
#include <cmath>

#include "lookout/agents/human.hpp"

namespace lookout::agents {

// A disc the human keeps away from: its centre, radius and velocity.
struct Disc {
  Vec2 position = Vec2::Zero();
  double radius = 0.3;
  Vec2 velocity = Vec2::Zero();
};

namespace disc_push {

// exp, bounded: a range of a few millimetres must not overflow to infinity.
inline double boundedExp(double x) { return std::exp(std::min(x, 50.0)); }

// anisotropicWeight with |heading| given.
inline double weight(double lambda, const Vec2& heading, double heading_norm, const Vec2& towards_other) {
  const double norms = heading_norm * towards_other.norm();
  if (norms == 0.0) return 1.0;
  const double cos_phi = heading.dot(towards_other) / norms;
  return lambda + (1.0 - lambda) * 0.5 * (1.0 + cos_phi);
}

// ellipseSemiMinor with |offset| given.
inline double semiMinor(const Vec2& offset, double offset_norm, const Vec2& relative_step) {
  const double sum = offset_norm + (offset - relative_step).norm();
  const double squared = sum * sum - relative_step.squaredNorm();
  return squared > 0.0 ? 0.5 * std::sqrt(squared) : 0.0;
}

}  // namespace disc_push

class DiscPush {
 public:
  DiscPush(const Disc& self, const Vec2& heading, double strength, double range,
           const SocialForceParams& params)
      : self_(self), heading_(heading), heading_norm_(heading.norm()), strength_(strength),
        range_(range), params_(params) {}

  // The push of `other` (m/s^2): discRepulsion(self, heading, other, ...).
  Vec2 from(const Disc& other) const {
    const Vec2 offset = self_.position - other.position;
    const double distance = offset.norm();
    return push(offset, distance, closeness(other, offset, distance));
  }

  // exp((r_self + r_other - b) / B), the push's magnitude before the strength
  // and the anisotropy. Two humans with the same B and step_time get the same
  // bits from either side: the offset and the relative step only change
  // sign, and b is built from their norms; r_self + r_other commutes.
  double closeness(const Disc& other) const {
    const Vec2 offset = self_.position - other.position;
    return closeness(other, offset, offset.norm());
  }

  // The push of `other` given its closeness(other), worked out by either.
  Vec2 from(const Disc& other, double closeness) const {
    const Vec2 offset = self_.position - other.position;
    return push(offset, offset.norm(), closeness);
  }

 private:
  double closeness(const Disc& other, const Vec2& offset, double distance) const {
    const Vec2 step = (other.velocity - self_.velocity) * params_.step_time;
    const double b = disc_push::semiMinor(offset, distance, step);
    return disc_push::boundedExp((self_.radius + other.radius - b) / range_);
  }

  Vec2 push(const Vec2& offset, double distance, double closeness) const {
    // Two centres on one point: back off against the heading, deterministically.
    const Vec2 away = distance > 0.0 ? Vec2(offset / distance)
                                     : (heading_norm_ > 0.0 ? Vec2(-heading_.normalized())
                                                            : Vec2(-1.0, 0.0));
    const double magnitude =
        strength_ * closeness * disc_push::weight(params_.anisotropy, heading_, heading_norm_, -away);
    // -away points at the other; its right-hand normal passes it on the right.
    const Vec2 to_the_right(-away.y(), away.x());
    return magnitude * (away + params_.evasion * to_the_right);
  }

  Disc self_;
  Vec2 heading_;
  double heading_norm_;
  double strength_;
  double range_;
  const SocialForceParams& params_;
};

}  // namespace lookout::agents
