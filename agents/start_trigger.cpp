// Start triggers: each kind is a single test on this step's time and the
// robot's position (and, for a line, its position one step before).

#include "agents/start_trigger.hpp"

namespace lookout::agents {

bool robotCrossesLine(const sim::Segment& line, const Vec2& before, const Vec2& after) {
  if ((line.b - line.a).squaredNorm() == 0.0) return false;
  const bool left_before = sim::cross(line.a, line.b, before) >= 0.0;
  const bool left_after = sim::cross(line.a, line.b, after) >= 0.0;
  if (left_before == left_after) return false;
  return sim::segmentsIntersect(before, after, line.a, line.b);
}

bool triggerFires(const StartTrigger& trigger, double time, const Vec2& human, const Vec2& robot,
                  const std::optional<Vec2>& robot_before) {
  switch (trigger.kind) {
    case TriggerKind::Immediately:
      return true;
    case TriggerKind::AtTime:
      return time >= trigger.time_s;
    case TriggerKind::RobotWithin:
      return (robot - human).norm() <= trigger.distance_m;
    case TriggerKind::RobotCrossesLine:
      return robot_before.has_value() && robotCrossesLine(trigger.line, *robot_before, robot);
  }
  return false;
}

}  // namespace lookout::agents
