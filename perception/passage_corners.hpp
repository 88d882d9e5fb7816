#pragma once
// The `corners` passage rule (Lookout, issue 12). The paper's tests read the
// positions of the invisible humans, so a door whose second jamb got no human,
// or a pillar whose two humans stand closer than the triangle's 1.6 m base,
// is missed. This rule reads the map scan's corners themselves (V1, the wall
// end, with the side its gap hides) and the map around them, within
// max_distance and max_bearing of the heading:
// - door: a corner hiding space counter-clockwise and a later one hiding
//   space clockwise (the gap between them is what they hide), door_min to
//   door_max apart, the wall running on past each end along the line between
//   them, or back towards the robot square to it (the end of the corridor
//   the robot is in): a wall within jamb_in_line of the point 0.25 m on;
// - pillar: a corner hiding space clockwise and a later one hiding space
//   counter-clockwise (the visible face between them), both on one small
//   obstacle: its blocked cells, 8-connected, fit in a box of max_pillar and
//   stay off the map's edge;
// - wall: a corner used by neither, with a wall across from it (cast from
//   the corner perpendicular to the heading, towards the heading's other
//   side) wall_min_gap to wall_max_gap away.
// The nearest of the kind found first in that order; its invisible humans are
// those of the corners used (the planner's Pass Through keeps near them).

#include "lookout/perception/passages.hpp"
#include "lookout/sim/distance_field.hpp"

namespace lookout::perception {

Passage cornerPassage(const PerceptionResult& result, const sim::DistanceField& field, const PassageConfig& config);

}  // namespace lookout::perception
