#pragma once
// The planner's modes (paper section III-B). A detected passage (door,
// pillar or wall) switches to Pass Through: the invisible-human cost off and
// the speed capped; the mode is held hold_time seconds after the last
// detection. Within approaching_goal_distance of the goal the invisible-human
// cost is off as well (Approaching Goal). Pass Through wins when both apply:
// it is the more cautious of the two (it also caps the speed).

#include <optional>

#include "perception/perception_result.hpp"
#include "planner/planner_mode.hpp"
#include "planner/band/teb_config.hpp"

namespace lookout::planner {

class ModeSwitcher {
 public:
  explicit ModeSwitcher(const ModeConfig& config = {}) : config_(config) {}

  // The mode at `time` (s, episode time). A time earlier than the last one
  // seen starts afresh (a new episode).
  PlannerMode update(double time, perception::PassageKind passage, double distance_to_goal);

 private:
  ModeConfig config_;
  std::optional<double> last_detection_;
  std::optional<double> last_time_;
};

}  // namespace lookout::planner
