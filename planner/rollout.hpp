#pragma once
// A constant twist simulated forward from a pose: the timed trajectory a
// planner reports when it plans by command rather than by trajectory (the
// simple follower, the band planner's backing away).

#include "lookout/planner/local_planner.hpp"

namespace lookout::planner {

// Poses at t = 0, dt, 2 dt, ... up to horizon (inclusive when it is a whole
// number of steps), integrated exactly along the arc of (v, w). An empty
// trajectory when an input is not finite or dt <= 0.
TimedTrajectory rolloutTwist(const Pose2& start, const Twist& twist, double horizon, double dt);

}  // namespace lookout::planner
