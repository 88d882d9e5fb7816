// Cutting the global path at the lookahead.

#include "planner/local_goal.hpp"

#include "planner/polyline.hpp"

namespace lookout::planner {

LocalGoal localGoal(const std::vector<Vec2>& global_path, const Vec2& robot, double lookahead) {
  const PathProjection start = projectOntoPath(global_path, robot);
  const double end = start.arc_length + lookahead;
  LocalGoal out;
  out.is_path_end = end >= polylineLength(global_path);
  out.goal = pointAtArcLength(global_path, end);
  out.path.push_back(start.point);
  // The vertices strictly between the two cuts, then the goal.
  double s = 0.0;
  for (std::size_t i = 0; i < global_path.size(); ++i) {
    if (i > 0) s += (global_path[i] - global_path[i - 1]).norm();
    if (s > start.arc_length && s < end) out.path.push_back(global_path[i]);
  }
  out.path.push_back(out.goal);
  return out;
}

}  // namespace lookout::planner
