#pragma once
// Whether a straight move keeps a robot off the walls: the chord from a to b
// sampled every 2.5 cm (less than a grid cell of the maps in use), the
// distance field giving the exact wall distance at each sample. Shared by the
// simple follower's way round a person and the band planner's backing away.

#include "lookout/sim/distance_field.hpp"

namespace lookout::planner {

// Sample spacing along the chord, m.
inline constexpr double kChordSampleStep = 0.025;

// True when every sample of the chord a..b (both ends included) is at least
// `clearance` from the walls.
bool chordKeepsClearance(const sim::DistanceField& field, const sim::Vec2& a, const sim::Vec2& b,
                         double clearance);

}  // namespace lookout::planner
