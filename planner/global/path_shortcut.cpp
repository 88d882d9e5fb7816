// Line-of-sight shortcut of a grid path, cost-aware (see path_shortcut.hpp).
// A chord check costs time in proportion to its length, so the farthest
// reachable point is found by galloping (2, 4, 8, ... points ahead) and then
// bisecting, rather than one point at a time, which would be quadratic on long
// straight stretches.

#include "lookout/planner/global/path_shortcut.hpp"

#include <algorithm>

namespace lookout::planner {

namespace {

struct ChordCheck {
  const std::vector<Vec2>& points;
  const std::vector<double>& cost_to;
  const InflatedGrid& grid;
  sim::NearestSquareCache* walls;

  // A chord is acceptable when it is safe and costs no more than the path it replaces.
  bool acceptable(std::size_t from, std::size_t to) const {
    const double along_path = cost_to[to] - cost_to[from];
    const double chord = grid.segmentCost(points[from], points[to], walls);
    return chord <= along_path * (1.0 + 1e-6) && grid.segmentIsSafe(points[from], points[to]);
  }
};

}  // namespace

std::vector<Vec2> shortcutPath(const std::vector<Vec2>& points, const InflatedGrid& grid,
                               sim::NearestSquareCache* walls) {
  if (points.size() <= 2) return points;

  // Cost of the input path up to each point, measured the same way as a chord.
  std::vector<double> cost_to(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    cost_to[i] = cost_to[i - 1] + grid.segmentCost(points[i - 1], points[i], walls);
  }
  const ChordCheck check{points, cost_to, grid, walls};
  const std::size_t last = points.size() - 1;

  std::vector<Vec2> out{points.front()};
  std::size_t anchor = 0;
  while (anchor < last) {
    // Gallop: the next point is always kept; double the step while chords pass.
    std::size_t good = anchor + 1;
    std::size_t bad = last + 1;  // first known failure (last + 1: none yet)
    std::size_t step = 1;
    while (good < last) {
      const std::size_t probe = std::min(anchor + 2 * step, last);
      if (check.acceptable(anchor, probe)) {
        good = probe;
        step *= 2;
      } else {
        bad = probe;
        break;
      }
    }
    // Bisect between the last success and the first failure.
    while (bad - good > 1 && good < last) {
      const std::size_t mid = good + (bad - good) / 2;
      if (check.acceptable(anchor, mid)) {
        good = mid;
      } else {
        bad = mid;
      }
    }
    out.push_back(points[good]);
    anchor = good;
  }
  return out;
}

}  // namespace lookout::planner
