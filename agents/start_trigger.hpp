#pragma once
// When a human starts walking: at once, at a time, when the robot comes
// within a distance, or when the robot crosses a line.

#include <optional>

#include "agents/human.hpp"

namespace lookout::agents {

// True when the robot's centre moved across the segment `line` between two
// calls: `before` and `after` lie on different sides of the line through it,
// and the motion before -> after meets the segment itself (so passing beside
// an end does not count). A point exactly on the line counts as lying on its
// left side, so one crossing fires exactly once even when a step lands on the
// line. A degenerate line (a == b) is never crossed.
bool robotCrossesLine(const sim::Segment& line, const Vec2& before, const Vec2& after);

// Whether `trigger` fires at this step. `time` is the step's time, `human` the
// human's centre, `robot` the robot's centre now and `robot_before` at the
// previous step (none at the first step, when no crossing can be seen yet).
bool triggerFires(const StartTrigger& trigger, double time, const Vec2& human, const Vec2& robot,
                  const std::optional<Vec2>& robot_before);

}  // namespace lookout::agents
