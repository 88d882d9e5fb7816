#pragma once
// Shortening the A* path by line of sight on the inflated grid. A stretch of
// grid path is replaced by a straight chord when the chord is safe (see
// InflatedGrid::segmentIsSafe) and costs no more than the stretch it replaces,
// so the result keeps both the clearance and the preference for the middle of a
// corridor that the wall cost gave A*. Each replacement is a chord, so the
// shortened path is never longer than the input.

#include <vector>

#include "lookout/planner/global/inflated_grid.hpp"

namespace lookout::planner {

// Greedy from the first point: from each kept point, a far later point reachable
// by one acceptable chord (found by galloping and bisection). The first and last
// points are always kept. `walls`, when given, serves the chords' wall-cost
// look-ups (InflatedGrid::segmentCost): the same path.
std::vector<Vec2> shortcutPath(const std::vector<Vec2>& points, const InflatedGrid& grid,
                               sim::NearestSquareCache* walls = nullptr);

}  // namespace lookout::planner
