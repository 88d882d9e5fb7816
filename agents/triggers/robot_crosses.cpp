#include "lookout/agents/triggers/robot_crosses.hpp"

namespace lookout::agents {

namespace {

// The segment moved by `offset` along its unit normal.
sim::Segment shifted(const sim::Segment& line, double offset) {
  const Vec2 along = (line.b - line.a).normalized();
  const Vec2 normal(-along.y(), along.x());
  return {line.a + offset * normal, line.b + offset * normal};
}

}  // namespace

const sim::FieldListOf<RobotCrossesParams>& RobotCrosses::fieldList() {
  static const sim::FieldListOf<RobotCrossesParams> list = [] {
    sim::FieldListOf<RobotCrossesParams> l("robot_crosses's line.");
    l.segment(kName, &RobotCrossesParams::line).unitIs("m")
        .means("the human walks once the robot's centre crosses this segment, either way (moved along its "
               "normal by variation.humans.trigger_distance)");
    return l;
  }();
  return list;
}

bool RobotCrosses::fires(const TriggerMoment& moment) const {
  return moment.robot_before.has_value() && robotCrossesLine(params_.line, *moment.robot_before, moment.robot);
}

void RobotCrosses::vary(double distance_shift, double) { params_.line = shifted(params_.line, distance_shift); }

StartTrigger robotCrosses(const sim::Segment& line) {
  return StartTrigger(std::make_unique<RobotCrosses>(RobotCrossesParams{line}));
}

bool robotCrossesLine(const sim::Segment& line, const Vec2& before, const Vec2& after) {
  if ((line.b - line.a).squaredNorm() == 0.0) return false;
  const bool left_before = sim::cross(line.a, line.b, before) >= 0.0;
  const bool left_after = sim::cross(line.a, line.b, after) >= 0.0;
  if (left_before == left_after) return false;
  return sim::segmentsIntersect(before, after, line.a, line.b);
}

}  // namespace lookout::agents
