#pragma once
// The nearest_hidden placement (issue 12): instead of sliding the disc along
// the gap line V1V2 (Algorithm 1), take the candidate spot nearest to the
// corner V1 where a human's disc is clear of the map (distance-field
// clearance >= h_rad) and wholly hidden in the map scan, with hidden_margin
// to spare: every scan ray across the enlarged disc's angular extent stops
// before reaching it. On a
// scanned plan the free pocket behind a door jamb is often off the gap
// line; this finds it. Candidates lie on rings around V1, search_step apart,
// out to search_radius, nearest first.

#include <optional>

#include "lookout/perception/invisible_humans.hpp"

namespace lookout::perception {

// True when no ray of the scan reaches the disc (centre, radius): for each
// ray within the disc's angular extent, the ray's range is below the
// distance at which it would enter the disc. A disc with no ray across it
// (outside the scan's field) counts as hidden, as in hiddenInScan.
bool discHiddenInScan(const Scan& scan, const Vec2& centre, double radius);

std::optional<InvisibleHuman> nearestHiddenSpot(const CornerPair& corner, const Scan& map_scan,
                                                const sim::DistanceField& field, const InvisibleHumanConfig& config);

}  // namespace lookout::perception
