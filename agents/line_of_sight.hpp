#pragma once
// What a human can see: a straight line of sight against the static map and a
// field of view around its heading.
//
// The grid traversal (Amanatides and Woo, 1987) visits every cell the segment
// passes through, in order from its start. Where the segment goes exactly
// through a cell corner it visits both cells beside the corner as well, so a
// wall one cell thick drawn diagonally (cells touching only at corners) never
// lets a line slip through. Cells are half-open, [cx, cx + 1) x [cy, cy + 1) in
// grid units, as in OccupancyGrid::cellOf.

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "lookout/sim/geometry.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::agents {

using sim::Vec2;

// Calls visit(cx, cy) for every cell the segment a-b touches, from a's cell to
// b's, corners included as above. visit returns false to stop early. Cells
// outside the grid are visited too (the caller decides what they mean). Does
// nothing when a or b is not finite.
template <class Visit>
void traverseCells(const sim::OccupancyGrid& grid, const Vec2& a, const Vec2& b, Visit&& visit) {
  if (!a.allFinite() || !b.allFinite() || grid.resolution() <= 0.0) return;
  // Grid units: one cell is 1 x 1, cell (0, 0) spans [0, 1) x [0, 1).
  const Vec2 u0 = (a - grid.origin()) / grid.resolution();
  const Vec2 u1 = (b - grid.origin()) / grid.resolution();
  const Vec2 d = u1 - u0;
  sim::CellIndex cell = grid.cellOf(a);
  const sim::CellIndex last = grid.cellOf(b);
  const int step_x = d.x() > 0.0 ? 1 : (d.x() < 0.0 ? -1 : 0);
  const int step_y = d.y() > 0.0 ? 1 : (d.y() < 0.0 ? -1 : 0);
  // Segment parameter t in [0, 1] at the next vertical / horizontal cell
  // boundary, and how much t grows from one boundary to the next.
  const double inf = INFINITY;
  const double delta_x = step_x != 0 ? 1.0 / std::abs(d.x()) : inf;
  const double delta_y = step_y != 0 ? 1.0 / std::abs(d.y()) : inf;
  double next_x = step_x > 0 ? (cell.x() + 1 - u0.x()) * delta_x
                             : (step_x < 0 ? (u0.x() - cell.x()) * delta_x : inf);
  double next_y = step_y > 0 ? (cell.y() + 1 - u0.y()) * delta_y
                             : (step_y < 0 ? (u0.y() - cell.y()) * delta_y : inf);
  // Through a corner when both boundaries come at the same t, up to rounding.
  const double tie = 1e-9;
  // The walk needs exactly |dx| + |dy| steps; the bound only guards rounding.
  const long max_steps = std::labs(static_cast<long>(last.x()) - cell.x()) +
                         std::labs(static_cast<long>(last.y()) - cell.y()) + 2;
  if (!visit(cell.x(), cell.y())) return;
  for (long n = 0; n < max_steps; ++n) {
    if (cell == last) return;
    // Past b (a little slack so that rounding cannot skip b's own cell).
    if (std::min(next_x, next_y) > 1.0 + tie) return;
    if (std::abs(next_x - next_y) <= tie) {
      // The two cells beside the corner, then the diagonal one.
      if (!visit(cell.x() + step_x, cell.y())) return;
      if (!visit(cell.x(), cell.y() + step_y)) return;
      cell += sim::CellIndex(step_x, step_y);
      next_x += delta_x;
      next_y += delta_y;
    } else if (next_x < next_y) {
      cell.x() += step_x;
      next_x += delta_x;
    } else {
      cell.y() += step_y;
      next_y += delta_y;
    }
    if (!visit(cell.x(), cell.y())) return;
  }
}

// True when no blocked cell (occupied or unknown) of the grid lies on the
// segment a-b. Only cells inside the grid block: beyond its edge there is no
// static geometry in the world either. False when a or b is not finite.
bool lineOfSight(const sim::OccupancyGrid& grid, const Vec2& a, const Vec2& b);

// True when target lies within range of eye and within +-fov/2 of heading
// (both limits included). A target at the eye itself counts as seen.
bool inFieldOfView(const Vec2& eye, double heading, double fov, double range, const Vec2& target);

}  // namespace lookout::agents
