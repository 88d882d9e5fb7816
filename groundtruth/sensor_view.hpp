#pragma once
// What the robot's map sensor can see, computed from the map alone: exact
// ray casts through the occupancy grid (a cell-by-cell walk that returns
// where the ray enters its first blocked cell), the visibility polygon, and
// whether any part of a disc is in view. Written apart from perception's ray
// caster on purpose: the referee must not share the detector's bugs.
//
// Blocked means occupied, unknown or off the map, as for the map scan.

#include <vector>

#include "lookout/sim/geometry.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::groundtruth {

using sim::Pose2;
using sim::Vec2;

// The paper's custom laser: 270 degrees about the heading, 7 m.
struct SensorView {
  double field_of_view = 270.0 * sim::kPi / 180.0;  // rad, centred on the heading (reference code)
  double range = 7.0;                               // m (reference code)
};

// Metres from `origin` along `angle` (world frame) to the first blocked
// cell's boundary, at most max_range; 0 when origin is in a blocked cell.
double castRay(const sim::OccupancyGrid& grid, const Vec2& origin, double angle, double max_range);

// The visibility polygon: the sensor's position, then the end points of rays
// every `step` radians across the field of view, counter-clockwise. With a
// 270 degree view the polygon is the visible region up to the gaps between
// rays (a 0.1 degree step leaves at most 1.2 cm at 7 m).
sim::Polygon visibilityPolygon(const sim::OccupancyGrid& grid, const Pose2& sensor, const SensorView& view,
                               double step = 0.1 * sim::kPi / 180.0);

// True when some point of the disc (centre, radius) is in view: within the
// field of view and the range, and not behind a blocked cell. Rays are cast
// across the disc's angular extent at most 1 cm apart at its distance, each
// only as far as the disc, so the answer is exact to that spacing.
bool discInView(const sim::OccupancyGrid& grid, const Pose2& sensor, const SensorView& view, const Vec2& centre,
                double radius);

}  // namespace lookout::groundtruth
