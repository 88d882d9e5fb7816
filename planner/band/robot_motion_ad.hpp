#pragma once
// The robot's position, velocity and time at pose k of the band as Eigen
// AutoDiff scalars, for the human-aware terms whose gradients are derived
// automatically. Six active variables: the two poses of the interval that
// gives the velocity (k's own, or k - 1's for the last pose), its dt, and t_k.

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "lookout/planner/band/terms/cost_term.hpp"

namespace lookout::planner {

using AdDerivatives = Eigen::Matrix<double, 6, 1>;
using Ad = Eigen::AutoDiffScalar<AdDerivatives>;
using AdVec2 = Eigen::Matrix<Ad, 2, 1>;

struct RobotMotionAd {
  int segment = 0;  // the interval [segment, segment + 1] giving the velocity
  int pose = 0;     // k
  AdVec2 position;
  AdVec2 velocity;  // (p_{segment+1} - p_segment) / dt_segment
  Ad t;             // time of pose k
};

// Requires band.size() >= 2 and 0 <= k < band.size().
RobotMotionAd robotMotionAt(const Band& band, int k);

// Adds scale * d(.)/d(variable) for the six variables into grad.
void addAdGradient(const RobotMotionAd& motion, const AdDerivatives& derivatives, double scale,
                   BandGradient& grad);

// A human's predicted position at the (active) time t, linear in t around
// t's value, from the human's sample there (HumanMotion::sample(t.value())).
AdVec2 humanPositionAd(const HumanMotion::Sample& at_t, const Ad& t);

}  // namespace lookout::planner
