#pragma once
// Ear-clipping triangulation of a simple polygon, so that GL (which fills
// only convex shapes correctly) can fill the scenario's wall polygons, convex
// or not. Done once per episode, so the O(n^2) method is plenty.

#include <vector>

#include "lookout/sim/geometry.hpp"

namespace lookout::render {

// Corners of the triangles, three per triangle, in counter-clockwise order.
// A polygon with fewer than 3 points, or degenerate, gives what it can
// (possibly nothing); never throws.
std::vector<sim::Vec2> triangulate(const sim::Polygon& polygon);

}  // namespace lookout::render
