#pragma once
// The passage ahead of the robot, from the map's geometry alone (the issue's
// definitions, after the paper's Fig. 3), the nearest of:
// - door: two occluding wall ends 0.7 to 2.0 m apart whose hidden sides face
//   each other (the gap between them is open), their walls running on away
//   from the gap roughly along the line between them (a door in a wall), or
//   back towards the robot square to that line (the end of the corridor the
//   robot is in: the paper's "openings and endings of the corridors");
// - pillar: an isolated obstacle (its blocked cells, 8-connected, fit in a
//   box of max_pillar metres and do not reach the map's edge), occluding
//   space on both sides;
// - wall: one occluding wall end, not part of a door or a pillar, with a
//   wall across from it (cast from the corner perpendicular to the heading,
//   towards the robot's side) 0.7 to 3.0 m away;
// - none.
// Only corners within max_distance of the robot and max_bearing of its
// heading count ("ahead"). Doors first, then pillars, then walls: a door's
// jamb is not also called a wall passage.

#include <vector>

#include "lookout/groundtruth/occluding_corners.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/name_table.hpp"

namespace lookout::groundtruth {

enum class PassageKind { None, Door, Pillar, Wall };
// none, door, pillar, wall: the names perception's passage detector uses.
const sim::NameTable<PassageKind>& passageKindNames();

struct PassageRules {
  double max_distance = 3.0;                     // m (issue 12; the reference code's wall range)
  double max_bearing = 60.0 * sim::kPi / 180.0;  // rad either side of the heading (Lookout)
  double min_door = 0.7;                         // m (issue 12)
  double max_door = 2.0;                         // m (issue 12)
  double in_line = 0.15;                         // m: a wall within this of the point 0.25 m past each end
  double max_pillar = 2.0;                       // m, the pillar's bounding box (Lookout)
  double min_wall_gap = 0.7;                     // m across a wall passage (as a door)
  double max_wall_gap = 3.0;                     // m (the triangle's base limit, paper)
};

struct PassageTruth {
  PassageKind kind = PassageKind::None;
  Vec2 a = Vec2::Zero();  // door: one jamb; pillar: its nearest point; wall: the wall end
  Vec2 b = Vec2::Zero();  // door: the other jamb; wall: the point across; pillar: = a
  double distance = 0.0;  // m from the robot to the passage's nearer point
};

PassageTruth passageAhead(const sim::DistanceField& field, const Sweep& sweep, const PassageRules& rules = {});

}  // namespace lookout::groundtruth
