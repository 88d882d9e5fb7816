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

Vec2 drivingForce(const Vec2& desired_velocity, const Vec2& velocity, double relaxation_time) {
  return (desired_velocity - velocity) / relaxation_time;
}

double anisotropicWeight(double lambda, const Vec2& heading, const Vec2& towards_other) {
  return disc_push::weight(lambda, heading, heading.norm(), towards_other, towards_other.norm());
}

double ellipseSemiMinor(const Vec2& offset, const Vec2& relative_step) {
  return disc_push::semiMinor(offset, offset.norm(), relative_step);
}

Vec2 discRepulsion(const Disc& self, const Vec2& heading, const Disc& other, double strength,
                   double range, const SocialForceParams& params) {
  return DiscPush(self, heading, strength, range, params).from(other);
}

Vec2 wallRepulsion(const sim::DistanceField& field, const Vec2& position, double radius,
                   double strength, double range, double cutoff, sim::NearestSquareCache* walls) {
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
  const sim::DistanceField::SquareHit hit =
      walls != nullptr ? walls->nearestSquare(position) : field.nearestSquare(position);
  if (!hit.found || !(hit.distance > 0.0)) return Vec2::Zero();  // no walls, or away undefined
  const Vec2 offset = position - hit.closest;
  const double norm = offset.norm();
  if (!(norm > 0.0)) return Vec2::Zero();
  return strength * disc_push::boundedExp((radius - hit.distance) / range) * Vec2(offset / norm);
}

}  // namespace lookout::agents
