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
    l.number("retreat_time", &C::retreat_time, between(0.0, 600.0)).unitIs("s")
        .means("how long the robot backs away once the wait is over (0: it does not)");
    l.number("retreat_speed", &C::retreat_speed, aboveUpTo(0.0, 10.0)).unitIs("m/s")
        .means("backing away, at most robot.limits.max_backward");
    l.number("retreat_near", &C::retreat_near, between(0.0, 100.0)).unitIs("m")
        .means("the robot backs away only with a visible person this near, centre to centre");
    l.number("relief_rate", &C::relief_rate, aboveUpTo(0.0, 10.0)).unitIs("m/s")
        .means("how fast the discs shrink while the wait goes on after the backing away");
    l.number("max_relief", &C::max_relief, between(0.0, 10.0)).unitIs("m")
        .means("the most the discs shrink");
    return l;
  }();
  return list;
}

PatienceStep Patience::update(double time, double remaining) {
  PatienceStep step;
  if (!std::isfinite(time) || !std::isfinite(remaining)) return step;
  const bool fresh = !last_time_ || time < *last_time_;
  if (fresh || remaining <= reference_ - config_.progress) {
    // Progress (or a new episode): a new wait; the relief reached carries
    // over and fades at the rate it grew, so that the robot is not pushed
    // back the moment it gets going.
    carried_ = fresh ? 0.0 : last_relief_;
    carried_since_ = time;
    reference_ = remaining;
    since_ = time;
  }
  last_time_ = time;
  if (!config_.enabled) return step;
  step.relief = std::max(0.0, carried_ - config_.relief_rate * (time - carried_since_));
  const double waiting = time - since_ - config_.after;
  // The backing away comes back every after + retreat_time while the wait lasts.
  const double cycle = std::fmod(time - since_, config_.after + config_.retreat_time);
  step.retreat = waiting > 0.0 && cycle > config_.after;
  if (waiting > config_.retreat_time) {
    step.relief = std::max(step.relief, std::min(config_.max_relief,
                                                 config_.relief_rate * (waiting - config_.retreat_time)));
  }
  last_relief_ = step.relief;
  return step;
}

double remainingAlong(const std::vector<sim::Vec2>& path, const sim::Vec2& robot) {
  if (path.empty()) return 0.0;
  return std::max(0.0, polylineLength(path) - projectOntoPath(path, robot).arc_length);
}

}  // namespace lookout::planner
