#pragma once
// A closed loop for the band planner tests: the planner is asked for a
// command every 0.1 s, the command goes through sim::DiffDrive (the PR2's
// speed and acceleration limits) and the robot is integrated as a unicycle
// every 0.01 s. Visible humans move at constant velocity; everything else the
// planner sees is fixed. No Box2D, no perception: only the planner is tested.

#include <limits>
#include <string>
#include <vector>

#include "lookout/perception/perception_result.hpp"
#include "lookout/planner/local_planner.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::planner::testing {

// The robot the planner tests plan for: the paper's PR2 (radius 0.34 m,
// 0.7 m/s, 1.2 rad/s, 0.3 m/s^2, 0.4 rad/s^2), as sim::DiffDrive's defaults.
inline const sim::RobotDescription kPr2{};

struct LoopSetup {
  Pose2 start;
  Vec2 goal = Vec2::Zero();
  std::vector<Vec2> path;  // the global path, start to goal
  const sim::DistanceField* field = nullptr;
  std::vector<PlannedHuman> humans;  // moving at their velocity from t = 0
  std::vector<InvisibleHuman> invisible_humans;
  perception::PassageKind passage = perception::PassageKind::None;
  double passage_until = std::numeric_limits<double>::infinity();  // s: passage reported before this
  double time_limit = 30.0;
  double goal_tolerance = 0.05;  // m: arrived when this close and (nearly) at rest
};

struct LoopSample {
  double t = 0.0;
  Pose2 pose;
  double v = 0.0;  // applied forward speed
  std::vector<Vec2> humans;  // visible humans' positions
};

struct LoopResult {
  std::vector<LoopSample> samples;  // every 0.01 s
  std::vector<LocalPlannerOutput> outputs;  // every 0.1 s
  double arrival_time = std::numeric_limits<double>::quiet_NaN();
  int failures = 0;  // outputs with ok = false
};

LoopResult runClosedLoop(LocalPlanner& planner, const LoopSetup& setup);

// A free grid of width x height metres at 0.05 m with a one-cell wall all
// around, and boxes [x0, x1] x [y0, y1] (metres) occupied.
struct Box {
  double x0, y0, x1, y1;
};
sim::OccupancyGrid boxWorld(double width, double height, const std::vector<Box>& boxes);

// A straight path from a to b, a point every 0.1 m.
std::vector<Vec2> straightPath(const Vec2& a, const Vec2& b);

}  // namespace lookout::planner::testing
