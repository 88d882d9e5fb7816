#pragma once
// The repulsion of discs on one human (social_force.hpp's discRepulsion),
// for the crowd's inner loop over neighbours: what depends on the human
// alone (its heading's length) is worked out once, the code is inline so
// that the loop holds no calls but exp, and what depends on the pair alone
// (direction, exp) can be worked out once and used by both. discRepulsion,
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

// anisotropicWeight with |heading| and |towards_other| given.
inline double weight(double lambda, const Vec2& heading, double heading_norm, const Vec2& towards_other,
                     double towards_norm) {
  const double norms = heading_norm * towards_norm;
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

  // What one end of a pair works out: the unit vector from the other to
  // this human, its length (1 give or take rounding), and the closeness
  // exp((r_self + r_other - b) / B), the magnitude before the strength and
  // the anisotropy. The other end's look is mirrored(): for centres apart
  // (the direction does not then come from the heading) and the same B and
  // step_time it is the same bits. The offset and the relative step only
  // change sign, and away, b and the norms are built from them and their
  // norms; r_self + r_other commutes.
  struct Look {
    Vec2 away = Vec2::Zero();
    double away_norm = 0.0;
    double closeness = 0.0;

    Look mirrored() const { return {-away, away_norm, closeness}; }
  };

  Look look(const Disc& other) const {
    Look look = exponentOf(other);
    look.closeness = disc_push::boundedExp(look.closeness);
    return look;
  }

  // look(other) with the exponent (r_self + r_other - b) / B in place of
  // its exp: for a loop that takes many exps in a row, each independent
  // of the one before.
  Look exponentOf(const Disc& other) const {
    const Vec2 offset = self_.position - other.position;
    const double distance = offset.norm();
    // Two centres on one point: back off against the heading, deterministically.
    const Vec2 away = distance > 0.0 ? Vec2(offset / distance)
                                     : (heading_norm_ > 0.0 ? Vec2(-heading_.normalized())
                                                            : Vec2(-1.0, 0.0));
    const Vec2 step = (other.velocity - self_.velocity) * params_.step_time;
    const double b = disc_push::semiMinor(offset, distance, step);
    // |-away| = |away|: the norm of the direction towards the other.
    return {away, away.norm(), (self_.radius + other.radius - b) / range_};
  }

  // The push (m/s^2) of what this human sees in `look`.
  Vec2 from(const Look& look) const {
    const double magnitude = strength_ * look.closeness *
                             disc_push::weight(params_.anisotropy, heading_, heading_norm_, -look.away, look.away_norm);
    // -away points at the other; its right-hand normal passes it on the right.
    const Vec2 to_the_right(-look.away.y(), look.away.x());
    return magnitude * (look.away + params_.evasion * to_the_right);
  }

  // The push of `other`: discRepulsion(self, heading, other, ...).
  Vec2 from(const Disc& other) const { return from(look(other)); }

 private:
  Disc self_;
  Vec2 heading_;
  double heading_norm_;
  double strength_;
  double range_;
  const SocialForceParams& params_;
};

}  // namespace lookout::agents
