#include "lookout/agents/triggers/robot_within.hpp"

#include <algorithm>

namespace lookout::agents {

const sim::FieldListOf<RobotWithinParams>& RobotWithin::fieldList() {
  static const sim::FieldListOf<RobotWithinParams> list = [] {
    sim::FieldListOf<RobotWithinParams> l("robot_within's distance.");
    // Positive: the robot's centre can never reach the human's own.
    l.number(kName, &RobotWithinParams::distance_m, sim::aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("the human walks once the robot's centre is this close to the human's, centre to centre "
               "(moved by variation.humans.trigger_distance)");
    return l;
  }();
  return list;
}

bool RobotWithin::fires(const TriggerMoment& moment) const {
  return (moment.robot - moment.human).norm() <= params_.distance_m;
}

void RobotWithin::vary(double distance_shift, double) {
  params_.distance_m = std::max(0.05, params_.distance_m + distance_shift);
}

StartTrigger robotWithin(double distance_m) {
  return StartTrigger(std::make_unique<RobotWithin>(RobotWithinParams{distance_m}));
}

}  // namespace lookout::agents
