// Watching progress to the goal, and the relief it gives when there is none.

#include "lookout/planner/band/patience.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/planner/polyline.hpp"
#include "lookout/sim/field_checks.hpp"

namespace lookout::planner {

const sim::FieldListOf<PatienceConfig>& patienceFields() {
  using sim::aboveUpTo;
  using sim::between;
  using C = PatienceConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("Patience: held without progress, the human-aware profiles let people come closer, a "
                          "little more each second (the freezing robot).");
    l.boolean("enabled", &C::enabled).means("false: the robot keeps its distance from people however long it waits");
    l.number("after", &C::after, aboveUpTo(0.0, 3600.0)).unitIs("s")
        .means("this long without progress before the people's discs are planned smaller");
    l.number("progress", &C::progress, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("this much less way to the goal along the global path counts as progress");
    l.number("relief_rate", &C::relief_rate, aboveUpTo(0.0, 10.0)).unitIs("m/s")
        .means("how fast the discs shrink while the wait goes on");
    l.number("max_relief", &C::max_relief, between(0.0, 10.0)).unitIs("m")
        .means("the most the discs shrink");
    return l;
  }();
  return list;
}

double Patience::update(double time, double remaining) {
  if (!std::isfinite(time) || !std::isfinite(remaining)) return 0.0;
  if (!last_time_ || time < *last_time_ || remaining <= reference_ - config_.progress) {
    reference_ = remaining;
    since_ = time;
  }
  last_time_ = time;
  if (!config_.enabled) return 0.0;
  const double waiting = time - since_ - config_.after;
  if (!(waiting > 0.0)) return 0.0;
  return std::min(config_.max_relief, config_.relief_rate * waiting);
}

double remainingAlong(const std::vector<sim::Vec2>& path, const sim::Vec2& robot) {
  if (path.empty()) return 0.0;
  return std::max(0.0, polylineLength(path) - projectOntoPath(path, robot).arc_length);
}

}  // namespace lookout::planner
