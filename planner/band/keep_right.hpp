#pragma once
// Keeping to the right: the local path moved towards its right by up to
// `shift`, as far as the walls leave room (the robot's radius plus
// `wall_margin` clear). A blind corner is then taken wide, on the outside of
// a left turn, leaving the inner line, where a person coming round it
// walks, free; and in a corridor the robot walks on its right, where people
// expect it. The human-aware profiles only; 0 turns it off.

#include <vector>

#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

using sim::Vec2;

struct KeepRightConfig {
  double shift = 0.0;        // m, the largest move to the right; 0: off
  double ramp = 0.6;         // m of path over which the move grows to its full size
  double wall_margin = 0.1;  // m beyond the robot's radius
};

// The `planner.teb.keep_right` keys.
const sim::FieldListOf<KeepRightConfig>& keepRightFields();

// local_path (from the robot on) moved right, resampled at 0.1 m. The first
// point stays; each later one moves by the least of shift x ramp share, the
// largest 0.05 m step whose point keeps radius + wall_margin from the walls
// (counted up from 0, so never through a wall), and its neighbours' moves
// plus 0.05 m (no kinks). With keep_end the last point stays too (the goal
// itself), the moves ramping down to it. Unchanged with shift 0 or fewer than
// two points.
std::vector<Vec2> keptRight(const std::vector<Vec2>& local_path, const sim::DistanceField& field,
                            double robot_radius, bool keep_end, const KeepRightConfig& config);

}  // namespace lookout::planner
