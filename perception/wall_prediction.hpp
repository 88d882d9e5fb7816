#pragma once
// A track's prediction that walks along walls rather than through them.
//
// The tracker predicts a person at their estimated velocity. Where that line
// runs into a wall within the horizon (someone stepping out of a door into a
// corridor, someone rounding a corner), a straight prediction puts them inside
// the wall while they turn along it, and the planner keeps clear of the wrong
// place: the robot stops beside the line the person actually walks, and is
// walked into. Here the prediction is walked in steps; when a step would bring
// the person's centre within radius + wall_margin of the walls, the part of
// the velocity into the wall is dropped and the rest scaled back to the
// person's speed (they turn along the wall, at their pace). Walking nearly
// head-on into a wall (less than a fifth of the speed left along it), or where
// even the turned step would overlap it, the person is predicted to stop.
// Nothing is random; the same track gives the same poses.

#include <vector>

#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::perception {

using sim::Pose2;
using sim::Vec2;

struct WallPredictionInput {
  Vec2 position = Vec2::Zero();  // the last observation
  Vec2 velocity = Vec2::Zero();  // m/s
  double yaw = 0.0;              // rad, reported while the person stands
  double radius = 0.3;           // m
  double wall_margin = 0.1;      // m beyond the radius at which the turn begins
};

// Poses at times start + k dt, k = 0..steps, after the last observation, each
// step of the walk at most dt long. The yaw is input.yaw until the first turn,
// then the heading of the predicted velocity. Without a field (null), the
// straight line throughout.
std::vector<Pose2> predictAlongWalls(const WallPredictionInput& input, const sim::DistanceField* field,
                                     double start, double dt, int steps);

}  // namespace lookout::perception
