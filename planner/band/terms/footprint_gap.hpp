#pragma once
// The gap between the robot's circular footprint at a band pose and a
// human's disc, as the invisible-human terms measure it, clamped from below
// so that a cost divided by it stays finite, with its gradient in the pose.

#include <algorithm>

#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

struct FootprintGap {
  double d = 0.0;                     // m, at least the clamp
  sim::Vec2 gradient = sim::Vec2::Zero();  // d d / d pose position; zero when clamped
};

inline FootprintGap footprintGap(const sim::Vec2& pose, double robot_radius, const sim::Vec2& human,
                                 double human_radius, double min_distance) {
  const sim::Vec2 offset = pose - human;
  const double centre = offset.norm();
  const double raw = centre - robot_radius - human_radius;
  FootprintGap gap;
  gap.d = std::max(raw, min_distance);
  if (raw > min_distance && centre > 1e-12) gap.gradient = offset / centre;
  return gap;
}

}  // namespace lookout::planner
