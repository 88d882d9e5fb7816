#pragma once
// Helbing and Molnar's social force model (1995), one term per function: the
// driving term towards the desired velocity, the repulsion of a disc (another
// human, or the robot once seen) and the repulsion of the walls.

#include "lookout/agents/disc_push.hpp"
#include "lookout/agents/human.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/nearest_square_cache.hpp"

namespace lookout::agents {

// The terms of one human's social force for one step (accelerations, m/s^2),
// kept apart so that tests and plots can tell what pushed a human.
struct ForceTerms {
  Vec2 driving = Vec2::Zero();
  Vec2 humans = Vec2::Zero();
  Vec2 robot = Vec2::Zero();
  Vec2 walls = Vec2::Zero();

  Vec2 total() const { return driving + humans + robot + walls; }
};

// (v0 e - v) / tau: relaxes the velocity towards the desired one in about tau.
Vec2 drivingForce(const Vec2& desired_velocity, const Vec2& velocity, double relaxation_time);

// lambda + (1 - lambda) (1 + cos phi) / 2, phi the angle between the human's
// heading and the direction towards what pushes it: 1 straight ahead, lambda
// straight behind. Both vectors need not be unit; a zero one gives 1.
double anisotropicWeight(double lambda, const Vec2& heading, const Vec2& towards_other);

// Helbing and Molnar's semi-minor axis b of the elliptical potential, with the
// relative step y = (v_other - v_self) * step_time:
// 2b = sqrt((|d| + |d - y|)^2 - |y|^2), d = self - other. b = |d| when y = 0
// (or step_time = 0); b shrinks when the two close in, so that the repulsion
// starts in time for walking speeds.
double ellipseSemiMinor(const Vec2& self_to_other_offset, const Vec2& relative_step);

// Repulsion of `other` on the human `self` with heading `heading`:
// A exp((r_self + r_other - b) / B) w(phi) (n + evasion t), where n points from
// the other to the human and t is n turned to pass the other on the right.
// For many others against one human, DiscPush gives the same bits faster.
Vec2 discRepulsion(const Disc& self, const Vec2& heading, const Disc& other, double strength,
                   double range, const SocialForceParams& params);

// Repulsion of the walls: A exp((r - c) / B) along awayFromObstacle, with c
// the clearance of the human's centre. Zero where the field has no obstacle
// or outside its grid (no walls there). With cutoff > 0 also zero where the
// walls are surely farther than cutoff, told by the field's stored nearest
// obstacle cell in constant time before the exact (slower the farther the
// walls) nearest-square search. With walls (a cache bound to field) the
// search reads the cell's kept candidate squares: the same bits.
Vec2 wallRepulsion(const sim::DistanceField& field, const Vec2& position, double radius,
                   double strength, double range, double cutoff = 0.0,
                   sim::NearestSquareCache* walls = nullptr);

}  // namespace lookout::agents
