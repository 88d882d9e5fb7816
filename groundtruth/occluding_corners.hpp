#pragma once
// The corners that hide space from the sensor, found on a fine sweep of the
// map (0.1 degree, ten times the map scan's resolution): two neighbouring
// rays whose end points are more than 0.5 m apart (the paper's gap test),
// the nearer end being the corner.

#include <vector>

#include "lookout/groundtruth/sensor_view.hpp"

namespace lookout::groundtruth {

struct Sweep {
  Pose2 sensor;
  std::vector<double> angles;  // world frame, increasing
  std::vector<double> ranges;  // m; view.range when nothing is hit
  Vec2 end(std::size_t i) const;
};

Sweep sweepView(const sim::OccupancyGrid& grid, const Pose2& sensor, const SensorView& view,
                double step = 0.1 * sim::kPi / 180.0);

struct OccludingCorner {
  Vec2 corner = Vec2::Zero();  // the nearer end: the wall's edge
  Vec2 far = Vec2::Zero();     // where the neighbouring ray lands, past the corner
  double bearing = 0.0;        // rad, of the corner in the robot frame
  int hidden_side = 0;         // +1: the hidden space is counter-clockwise of the corner's ray, -1 clockwise
  std::size_t ray = 0;         // the corner's ray in the sweep
};

struct CornerLimits {
  double gap = 0.5;                             // m between neighbouring end points (paper)
  double max_distance = 5.0;                    // m from the sensor (reference code)
  double max_bearing = 90.0 * sim::kPi / 180.0;  // rad either side of the heading (reference code)
};

// The corners within the limits, in sweep order; a corner within 0.2 m of
// one already found (the same edge seen by two ray pairs) is dropped.
std::vector<OccludingCorner> occludingCorners(const Sweep& sweep, const CornerLimits& limits = {});

}  // namespace lookout::groundtruth
