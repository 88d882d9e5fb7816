#pragma once
// `{at_time: S}`: the human walks from the first step at or after S seconds.

#include "lookout/agents/triggers/start_trigger.hpp"

namespace lookout::agents {

struct AtTimeParams {
  double time_s = 0.0;
};

class AtTime : public TriggerWith<AtTime, AtTimeParams> {
 public:
  static constexpr const char* kName = "at_time";
  static const sim::FieldListOf<AtTimeParams>& fieldList();

  using TriggerWith::TriggerWith;
  bool fires(const TriggerMoment& moment) const override;
  // The time shift moves the time, never before 0.
  void vary(double distance_shift, double time_shift) override;
};

StartTrigger atTime(double time_s);

}  // namespace lookout::agents
