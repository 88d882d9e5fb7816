// The local path moved to its right, as far as the walls allow.

#include "lookout/planner/band/keep_right.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/planner/polyline.hpp"

namespace lookout::planner {

namespace {

constexpr double kStep = 0.1;        // m between the moved path's points
constexpr double kShiftStep = 0.05;  // m between the moves tried, and the most two neighbours differ

}  // namespace

const sim::FieldListOf<KeepRightConfig>& keepRightFields() {
  using sim::aboveUpTo;
  using sim::between;
  using C = KeepRightConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("Keeping to the right: the local path moves right as far as the walls leave room "
                          "(cohan and cohan-invisible).");
    l.number("shift", &C::shift, between(0.0, 5.0)).unitIs("m")
        .means("the largest move to the right; 0: the paper's planner, on the global path");
    l.number("ramp", &C::ramp, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("the move grows from 0 at the robot to its full size over this much path");
    l.number("wall_margin", &C::wall_margin, between(0.0, 10.0)).unitIs("m")
        .means("the moved path keeps the robot's radius plus this from the walls");
    return l;
  }();
  return list;
}

std::vector<Vec2> keptRight(const std::vector<Vec2>& local_path, const sim::DistanceField& field,
                            double robot_radius, bool keep_end, const KeepRightConfig& config) {
  if (!(config.shift > 0.0) || local_path.size() < 2) return local_path;
  const std::vector<Vec2> points = resamplePolyline(local_path, kStep);
  const std::size_t n = points.size();
  if (n < 2) return local_path;
  const double clearance = robot_radius + config.wall_margin;
  const int most = static_cast<int>(std::floor(config.shift / kShiftStep + 1e-9));
  // Each point's right: the perpendicular of the mean of its segments' directions.
  // A point whose direction is not finite does not move.
  std::vector<Vec2> rights(n, Vec2::Zero());
  std::vector<char> movable(n, 0);
  for (std::size_t i = 1; i < n; ++i) {
    Vec2 t = (points[i] - points[i - 1]).normalized();
    if (i + 1 < n) t = (t + (points[i + 1] - points[i]).normalized()).normalized();
    if (!t.allFinite()) continue;
    rights[i] = Vec2(t.y(), -t.x());
    movable[i] = 1;
  }
  std::vector<int> steps(n, 0);  // each point's move, in kShiftStep
  double arc = 0.0;
  for (std::size_t i = 1; i < n; ++i) {
    arc += (points[i] - points[i - 1]).norm();
    if (!movable[i]) continue;
    const double share = std::min(1.0, arc / config.ramp + 1e-9);
    const int allowed = static_cast<int>(std::floor(most * share + 1e-6));
    int k = 0;
    while (k < allowed && field.clearanceAtLeast(points[i] + (k + 1) * kShiftStep * rights[i], clearance)) ++k;
    steps[i] = k;
  }
  if (keep_end) steps[n - 1] = 0;
  // No kinks: neighbours differ by one step at most (lowering keeps them clear).
  for (std::size_t i = 1; i < n; ++i) steps[i] = std::min(steps[i], steps[i - 1] + 1);
  for (std::size_t i = n - 1; i-- > 0;) steps[i] = std::min(steps[i], steps[i + 1] + 1);
  std::vector<Vec2> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = points[i] + steps[i] * kShiftStep * rights[i];
  return out;
}

}  // namespace lookout::planner
