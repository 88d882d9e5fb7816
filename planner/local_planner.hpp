#pragma once
// The local-planner interface: every profile (simple, smb, cohan,
// cohan-invisible) takes the same input and returns a command and the timed
// trajectory it planned.

#include <memory>
#include <string>
#include <vector>

#include "lookout/perception/perception_result.hpp"
#include "lookout/planner/planner_mode.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

using sim::Pose2;
using sim::Twist;
using sim::Vec2;

struct TimedPose {
  Pose2 pose;
  double t = 0.0;  // s from the start of the plan
};
using TimedTrajectory = std::vector<TimedPose>;

// The robot now; what it is (its footprint and limits) the planner was given
// when it was built (sim::RobotDescription).
struct RobotState {
  Pose2 pose;
  Twist twist;
};

// A human as the planner knows it (from perception): where it is, how it moves,
// and where it is predicted to be.
struct PlannedHuman {
  int id = -1;
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  double radius = 0.3;
  TimedTrajectory prediction;  // may be empty: constant velocity is assumed
};

// A place from which a human may step out (the paper's invisible human).
using perception::InvisibleHuman;

struct LocalPlannerInput {
  double time = 0.0;  // s, episode time
  RobotState robot;
  Pose2 goal;
  const std::vector<Vec2>* global_path = nullptr;  // from the robot towards the goal
  const sim::DistanceField* field = nullptr;       // static map clearance (and its grid)
  std::vector<PlannedHuman> humans;                // visible humans
  std::vector<InvisibleHuman> invisible_humans;
  perception::Passage passage;  // the passage detected this step (kind None when none)
  // Everything sensed this step, for a planner that reads more than the
  // above: the lidar's scan (full_scan) and the map scan among it (a Python
  // planner's observation); may be null. The scans' hit_human is the
  // simulator's labelling of the rays, which Lookout's own planners never
  // read: they know people only through `humans`.
  const perception::PerceptionResult* perception = nullptr;
};

// How much one cost term of an optimizing planner contributed to its plan.
struct TermCost {
  std::string name;
  double cost = 0.0;
};

struct LocalPlannerOutput {
  Twist command;
  TimedTrajectory trajectory;
  bool ok = true;          // false: the planner failed and the command is a fallback
  PlannerMode mode = PlannerMode::Normal;
  std::vector<TermCost> costs;  // optimizing planners: each term's cost at the plan; else empty
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  virtual LocalPlannerOutput plan(const LocalPlannerInput& input) = 0;
  virtual std::string name() const = 0;
};

}  // namespace lookout::planner
