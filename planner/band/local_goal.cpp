// Cutting the global path at the lookahead.

#include "lookout/planner/band/local_goal.hpp"

#include <cmath>

#include "lookout/planner/polyline.hpp"

namespace lookout::planner {

namespace {

// The polyline without the vertices that lie (within 1 mm) on the straight
// line through their neighbours: the same path, fewer segments to project on.
std::vector<Vec2> dropCollinear(const std::vector<Vec2>& points) {
  if (points.size() < 3) return points;
  std::vector<Vec2> out{points.front()};
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    const Vec2 a = out.back();
    const Vec2 c = points[i + 1];
    const double length = (c - a).norm();
    const double off = length > 1e-9 ? std::abs(sim::cross(a, c, points[i])) / length : 0.0;
    const bool between = (points[i] - a).dot(c - points[i]) > 0.0;
    if (off > 1e-3 || !between) out.push_back(points[i]);
  }
  out.push_back(points.back());
  return out;
}

}  // namespace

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
  out.path = dropCollinear(out.path);
  return out;
}

}  // namespace lookout::planner
