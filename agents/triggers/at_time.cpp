#include "lookout/agents/triggers/at_time.hpp"

#include <algorithm>

namespace lookout::agents {

const sim::FieldListOf<AtTimeParams>& AtTime::fieldList() {
  static const sim::FieldListOf<AtTimeParams> list = [] {
    sim::FieldListOf<AtTimeParams> l("at_time's time.");
    l.number(kName, &AtTimeParams::time_s, sim::between(0.0, 86400.0)).unitIs("s")
        .means("the human walks from the first step at or after this time (moved by variation.humans.trigger_time)");
    return l;
  }();
  return list;
}

bool AtTime::fires(const TriggerMoment& moment) const { return moment.time >= params_.time_s; }

void AtTime::vary(double, double time_shift) { params_.time_s = std::max(0.0, params_.time_s + time_shift); }

StartTrigger atTime(double time_s) { return StartTrigger(std::make_unique<AtTime>(AtTimeParams{time_s})); }

}  // namespace lookout::agents
