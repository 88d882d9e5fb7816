#pragma once
// The scenario schema: typed structs with defaults that a scenario file fills.
// See scenarios/library/*.yaml for examples and README.md for the reference.

#include <cstdint>
#include <string>
#include <vector>

#include "lookout/agents/human.hpp"
#include "lookout/perception/perception.hpp"
#include "lookout/planner/profiles.hpp"
#include "lookout/scenarios/episode_observer.hpp"
#include "lookout/scenarios/variation.hpp"
#include "lookout/sim/diff_drive.hpp"
#include "lookout/sim/robot_description.hpp"
#include "lookout/sim/walls.hpp"

namespace lookout::scenarios {

struct MapSpec {
  std::string file;           // a ROS map_server YAML, resolved to a path; empty: walls only
  double resolution = 0.05;   // m per cell of the grid the walls are drawn on (walls only)
  double margin = 0.5;        // m of free border around the walls (walls only)
  sim::Walls walls;           // drawn onto the grid and added to the world as exact shapes
};

struct RobotSpec {
  sim::Pose2 start;
  sim::Pose2 goal;
  double goal_tolerance = 0.3;  // m, centre to goal
  double radius = sim::RobotDescription{}.radius;  // m, circular footprint (the paper's PR2)
  sim::DiffDriveLimits limits;
  perception::PerceptionConfig perception;  // the robot's sensors and detectors

  // The robot as the planners see it: the footprint and the limits above.
  sim::RobotDescription description() const { return {radius, limits}; }
};

enum class CollisionRule { Never, Human, Static, Any };

struct SimulationSpec {
  double time_step = 0.01;      // s, physics
  double control_rate = 10.0;   // Hz, sensing, planning and recording
  double time_limit = 120.0;    // s, simulated
  std::uint64_t seed = 1;
  CollisionRule end_on_collision = CollisionRule::Never;
};

struct PlannerSpec {
  planner::PlannerParams params;  // profile name and its parameters
  double replan_period = 1.0;     // s between global re-plans from the robot's pose
};

// Where things were written, for errors found after parsing (a start inside
// a wall is only known once the map is loaded).
struct SourceLines {
  int map = 0;
  int map_resolution = 0;  // the map's line when the key is absent
  int robot_start = 0;
  bool robot_start_has_yaw = true;  // written as [x, y, yaw], not [x, y]
  int robot_goal = 0;
  std::vector<int> human_start;
  std::vector<std::vector<int>> human_route;
};

struct Scenario {
  std::string name;
  std::string description;
  std::string path;  // the file it was loaded from
  MapSpec map;
  RobotSpec robot;
  std::vector<agents::HumanConfig> humans;
  PlannerSpec planner;
  SimulationSpec simulation;
  RenderSettings render;
  Variation variation;  // how runs vary with the seed; off for `variation: none`
  SourceLines lines;
};

const char* collisionRuleName(CollisionRule rule);

}  // namespace lookout::scenarios
