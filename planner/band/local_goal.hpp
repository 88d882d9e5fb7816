#pragma once
// The local goal: the point `lookahead` metres along the global path from the
// robot's projection onto it (or the path's end, nearer), and the piece of
// path up to it, which the band starts from and the path term follows.

#include <vector>

#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

using sim::Vec2;

struct LocalGoal {
  Vec2 goal = Vec2::Zero();
  std::vector<Vec2> path;  // from the robot's projection to `goal`
  bool is_path_end = false;  // the goal is the global path's end: arrive at rest
};

// Requires a non-empty path.
LocalGoal localGoal(const std::vector<Vec2>& global_path, const Vec2& robot, double lookahead);

}  // namespace lookout::planner
