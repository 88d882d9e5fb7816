#pragma once
// One control step as Python sees it: a dict of NumPy arrays, the same for
// the environment's observation and a Python planner's argument.
//
//   time              s, episode time
//   robot             [x, y, yaw, v, w]          (m, rad, m/s, rad/s)
//   goal              [x, y, yaw]
//   scan              the lidar's ranges (m; range_max where nothing was hit)
//   scan_angles       each ray's angle from the robot's heading (rad)
//   scan_range_max    m
//   people            N x 8: [id, x, y, vx, vy, radius, visible, time_since_seen]
//                     every track, as the planners get it: an unseen person
//                     where its prediction puts it now, its radius grown by
//                     the track's uncertainty
//   invisible_humans  M x 4: [x, y, yaw, radius], the paper's invisible humans
//   global_path       K x 2: the global path from the robot to the goal
//   passage           "none", "door", "pillar" or "wall"
//
// The GIL must be held.

#include <pybind11/pybind11.h>

#include "lookout/planner/local_planner.hpp"

namespace lookout::python {

pybind11::dict observation(const planner::LocalPlannerInput& input);

}  // namespace lookout::python
