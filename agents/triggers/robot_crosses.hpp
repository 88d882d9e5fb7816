#pragma once
// `{robot_crosses: [[x1, y1], [x2, y2]]}`: the human walks once the robot's
// centre crosses the line, a segment (a doorway, a corridor's mouth).

#include "lookout/agents/triggers/start_trigger.hpp"

namespace lookout::agents {

struct RobotCrossesParams {
  // A placeholder of 1 m along x: a file always writes the line.
  sim::Segment line{Vec2(0.0, 0.0), Vec2(1.0, 0.0)};
};

class RobotCrosses : public TriggerWith<RobotCrosses, RobotCrossesParams> {
 public:
  static constexpr const char* kName = "robot_crosses";
  static const sim::FieldListOf<RobotCrossesParams>& fieldList();

  using TriggerWith::TriggerWith;
  // Only between two steps: at the first, no crossing can be seen yet.
  bool fires(const TriggerMoment& moment) const override;
  // The distance shift moves the line along its unit normal.
  void vary(double distance_shift, double time_shift) override;
};

StartTrigger robotCrosses(const sim::Segment& line);

// True when the robot's centre moved across the segment `line` between two
// calls: `before` and `after` lie on different sides of the line through it,
// and the motion before -> after meets the segment itself (so passing beside
// an end does not count). A point exactly on the line counts as lying on its
// left side, so one crossing fires exactly once even when a step lands on the
// line. A degenerate line (a == b) is never crossed.
bool robotCrossesLine(const sim::Segment& line, const Vec2& before, const Vec2& after);

}  // namespace lookout::agents
