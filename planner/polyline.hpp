#pragma once
// Paths as polylines of world points: length, projection of a point onto the
// path, the point a given arc length along it, and resampling. Shared by the
// global planner (resampling), the path follower (carrot) and, later, the
// optimizer (local goal ahead on the global path).

#include <vector>

#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

using sim::Vec2;

double polylineLength(const std::vector<Vec2>& points);

// The point of the path nearest to p. Ties go to the earliest segment.
struct PathProjection {
  Vec2 point = Vec2::Zero();  // on the path
  double arc_length = 0.0;    // m from the path's first point to `point`
  double distance = 0.0;      // m from p to `point`
  int segment = 0;            // `point` lies on points[segment]..points[segment + 1]
};
// Requires a non-empty path.
PathProjection projectOntoPath(const std::vector<Vec2>& points, const Vec2& p);

// The point arc_length metres along the path, clamped to its ends. Requires a
// non-empty path.
Vec2 pointAtArcLength(const std::vector<Vec2>& points, double arc_length);

// The path's unit direction at arc_length, taken over half_window metres
// either side of it (so a corner reads as the mean of its two legs); zero
// where the path has no length there. Requires a non-empty path.
Vec2 directionAtArcLength(const std::vector<Vec2>& points, double arc_length, double half_window = 0.05);

// Every original vertex kept, each segment cut into equal pieces of at most
// max_step metres. Consecutive duplicate points are dropped.
std::vector<Vec2> resamplePolyline(const std::vector<Vec2>& points, double max_step);

}  // namespace lookout::planner
