#pragma once
// The planner's modes (paper section III-B). A detected passage (door,
// pillar or wall) switches to Pass Through: the invisible-human cost off and
// the forward speed capped (backing away from someone who comes through keeps
// the robot's own limit); the mode is held hold_time seconds after the last
// detection. Within approaching_goal_distance of the goal the invisible-human
// cost is off as well (Approaching Goal). Pass Through wins when both apply:
// it is the more cautious of the two (it also caps the speed).

#include <optional>
#include <vector>

#include "lookout/perception/perception_result.hpp"
#include "lookout/planner/planner_mode.hpp"
#include "lookout/planner/band/teb_config.hpp"
#include "lookout/sim/diff_drive.hpp"

namespace lookout::planner {

// The Pass Through cap at `distance` (m) from the passage's nearest
// invisible human: pass_through_speed within pass_through_distance, farther
// sqrt(speed^2 + 2 braking (distance - pass_through_distance)).
double passThroughSpeed(const ModeConfig& config, double distance);

// The robot's limits as the mode leaves them: in Pass Through the forward
// speed is at most passThroughSpeed(config, distance); every other limit, the
// backward speed included, is the robot's.
sim::DiffDriveLimits limitsInMode(PlannerMode mode, const sim::DiffDriveLimits& robot, const ModeConfig& config,
                                  double distance = 0.0);

class ModeSwitcher {
 public:
  explicit ModeSwitcher(const ModeConfig& config = {}) : config_(config) {}

  // The mode at `time` (s, episode time). A time earlier than the last one
  // seen starts afresh (a new episode).
  PlannerMode update(double time, perception::PassageKind passage, double distance_to_goal);
  // The same, remembering where the passage's invisible humans stand (world
  // frame) for passageDistance() through the hold.
  PlannerMode update(double time, const perception::Passage& passage,
                     const std::vector<perception::InvisibleHuman>& invisible_humans, double distance_to_goal);

  // From `robot` to the nearest invisible human of the last passage detected
  // (infinity before any).
  double passageDistance(const sim::Vec2& robot) const;

 private:
  std::vector<sim::Vec2> passage_points_;
  ModeConfig config_;
  std::optional<double> last_detection_;
  std::optional<double> last_time_;
};

}  // namespace lookout::planner
