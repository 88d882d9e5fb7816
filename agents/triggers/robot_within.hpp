#pragma once
// `{robot_within: M}`: the human walks once the robot's centre is within M
// metres of the human's centre.

#include "lookout/agents/triggers/start_trigger.hpp"

namespace lookout::agents {

struct RobotWithinParams {
  double distance_m = 3.0;
};

class RobotWithin : public TriggerWith<RobotWithin, RobotWithinParams> {
 public:
  static constexpr const char* kName = "robot_within";
  static const sim::FieldListOf<RobotWithinParams>& fieldList();

  using TriggerWith::TriggerWith;
  bool fires(const TriggerMoment& moment) const override;
  // The distance shift moves the distance, never below 5 cm.
  void vary(double distance_shift, double time_shift) override;
};

StartTrigger robotWithin(double distance_m);

}  // namespace lookout::agents
