#pragma once
// What the episode records at each control step and hands to its observers
// (the log writer, the metrics, the renderer). Plain data, no behaviour.

#include <string>
#include <vector>

#include "lookout/perception/perception_result.hpp"
#include "lookout/planner/local_planner.hpp"
#include "lookout/sim/geometry.hpp"
#include "lookout/sim/world.hpp"

namespace lookout::scenarios {

struct HumanRecord {
  sim::Vec2 position = sim::Vec2::Zero();
  sim::Vec2 velocity = sim::Vec2::Zero();
  double yaw = 0.0;
  double radius = 0.3;
  bool active = false;   // walking its route
  bool visible = false;  // seen by the robot this step
  bool sees_robot = false;  // the human sees the robot (view cone and line of sight, agents/)
};

struct StepRecord {
  int index = 0;      // control step number, from 0
  double time = 0.0;  // s
  sim::Pose2 robot;
  double robot_radius = 0.34;  // m, the footprint
  sim::Twist twist;    // applied (measured) twist
  sim::Twist command;  // what the planner asked for
  std::vector<HumanRecord> humans;
  planner::TimedTrajectory plan;  // the local plan of this step
  std::vector<planner::TermCost> plan_costs;  // its cost per term (optimizing planners; else empty)
  std::vector<sim::Vec2> global_path;
  planner::PlannerMode mode = planner::PlannerMode::Normal;
  bool planner_ok = true;
  double planner_ms = 0.0;
  sim::ContactCounts contacts;  // cumulative
  perception::PerceptionResult perception;  // what the robot sensed this step
};

}  // namespace lookout::scenarios
