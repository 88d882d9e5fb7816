// The social force terms. Two choices beyond the brief's circular form, both
// needed for humans that pass each other without touching (a point-mass trial
// gave a closest approach of 0.23 m centre to centre head-on for two 0.3 m
// discs with the circular form and no evasion, 0.74 m with both below):
// - b of the elliptical potential on the relative velocity, so that two
//   humans closing at 2.6 m/s react early enough;
// - a sideways share of the repulsion (pass on the right), since head-on the
//   pure model pushes along the line of centres only and both stop.
// The anisotropy applies to discs only, not to walls: a wall behind a human
// pushed backwards must push back at full strength.

#include "lookout/agents/social_force.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::agents {

namespace {

// exp, bounded: a range of a few millimetres must not overflow to infinity.
double boundedExp(double x) { return std::exp(std::min(x, 50.0)); }

}  // namespace

Vec2 drivingForce(const Vec2& desired_velocity, const Vec2& velocity, double relaxation_time) {
  return (desired_velocity - velocity) / relaxation_time;
}

double anisotropicWeight(double lambda, const Vec2& heading, const Vec2& towards_other) {
  const double norms = heading.norm() * towards_other.norm();
  if (norms == 0.0) return 1.0;
  const double cos_phi = heading.dot(towards_other) / norms;
  return lambda + (1.0 - lambda) * 0.5 * (1.0 + cos_phi);
}

double ellipseSemiMinor(const Vec2& offset, const Vec2& relative_step) {
  const double sum = offset.norm() + (offset - relative_step).norm();
  const double squared = sum * sum - relative_step.squaredNorm();
  return squared > 0.0 ? 0.5 * std::sqrt(squared) : 0.0;
}

Vec2 discRepulsion(const Disc& self, const Vec2& heading, const Disc& other, double strength,
                   double range, const SocialForceParams& params) {
  const Vec2 offset = self.position - other.position;
  const double distance = offset.norm();
  // Two centres on one point: back off against the heading, deterministically.
  const Vec2 away = distance > 0.0 ? Vec2(offset / distance)
                                   : (heading.norm() > 0.0 ? Vec2(-heading.normalized())
                                                           : Vec2(-1.0, 0.0));
  const Vec2 step = (other.velocity - self.velocity) * params.step_time;
  const double b = ellipseSemiMinor(offset, step);
  const double magnitude = strength * boundedExp((self.radius + other.radius - b) / range) *
                           anisotropicWeight(params.anisotropy, heading, -away);
  // -away points at the other; its right-hand normal passes it on the right.
  const Vec2 to_the_right(-away.y(), away.x());
  return magnitude * (away + params.evasion * to_the_right);
}

Vec2 wallRepulsion(const sim::DistanceField& field, const Vec2& position, double radius,
                   double strength, double range, double cutoff) {
  // One nearest-square look-up for both the clearance and the direction
  // (DistanceField::clearance and awayFromObstacle would each make it): the
  // same values as those two calls.
  if (!field.grid().contains(position)) return Vec2::Zero();
  const sim::CellIndex cell = field.grid().cellOf(position);
  if (!field.grid().inBounds(cell.x(), cell.y()) || field.grid().at(cell.x(), cell.y()) != sim::Cell::Free) {
    return Vec2::Zero();  // clearance 0 and no direction: no push
  }
  // The exact clearance is at least the centre-to-centre distance to the
  // nearest obstacle cell less a cell's diagonal (half of it from the point
  // to its cell's centre, half from the obstacle's centre to its square).
  if (cutoff > 0.0 &&
      field.cellDistance(cell.x(), cell.y()) - std::sqrt(2.0) * field.grid().resolution() > cutoff) {
    return Vec2::Zero();
  }
  const sim::DistanceField::SquareHit hit = field.nearestSquare(position);
  if (!hit.found || !(hit.distance > 0.0)) return Vec2::Zero();  // no walls, or away undefined
  const Vec2 offset = position - hit.closest;
  const double norm = offset.norm();
  if (!(norm > 0.0)) return Vec2::Zero();
  return strength * boundedExp((radius - hit.distance) / range) * Vec2(offset / norm);
}

}  // namespace lookout::agents
