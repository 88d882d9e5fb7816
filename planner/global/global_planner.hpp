#pragma once
// The global path: A* over the 8-connected grid inflated by the robot's radius,
// with a step cost that rises near walls, then shortened by line of sight and
// resampled. The local planners follow (simple) or track (the optimizer) it.
//
// Traversable cell: the clearance of its centre (distance field, and the grid's
// edge) is at least InflatedGrid::safeClearance(), a hair above the robot's radius.
// Step cost: the step's length (resolution, or sqrt(2) * resolution diagonally)
// times the mean of the two cells' factors 1 + cost_weight * max(0,
// cost_distance - clearance) / cost_distance. A diagonal step needs both cells it
// passes between to be traversable (no cut corners). Heuristic: the octile
// distance, admissible since every factor is >= 1.
//
// Search: A* from the start at every plan (the default), or the goal field:
// one Dijkstra from the goal over every reachable cell when the goal cell
// changes, then each plan follows the field down from the start (no search).
// Both give a path of the least cost; where several paths tie they may pick
// different ones, so the goal field changes logs.
//
// "No path" is an expected outcome, not an error: found = false and a reason.

#include <string>
#include <vector>

#include "lookout/planner/global/grid_search.hpp"
#include "lookout/planner/global/inflated_grid.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::planner {

enum class GlobalSearch { AStar, GoalField };

struct GlobalPlannerConfig {
  GlobalSearch search = GlobalSearch::GoalField;
  double cost_distance = 1.0;  // m: beyond this clearance no extra cost
  double cost_weight = 2.0;    // extra step-cost factor at zero clearance
  double snap_radius = 0.5;  // m: a start or goal inside the inflated walls moves this far at most
  bool shortcut = true;      // shorten the A* path by line of sight
  double resample_step = 0.1;  // m, the largest spacing of the output points (<= 0: no resampling)
  // When the episode replans (read by scenarios::Episode at every planner.replan_period):
  double replan_stray_distance = 0.5;  // m: > 0: replan only when the robot is this far from the path
  double replan_safety_period = 10.0;  // s: with the above, replan at least this often anyway
};

// The `planner.global` keys.
const sim::FieldListOf<GlobalPlannerConfig>& globalPlannerFields();

struct GlobalPath {
  bool found = false;
  std::vector<Vec2> points;  // world coords, start..goal, shortened and resampled
  double length = 0.0;       // m, of points
  std::string reason;        // why there is no path (empty when found)

  // The A* path itself: the start, the centres of the cells where the grid path
  // turns, the goal. For tests and drawing.
  std::vector<Vec2> raw_points;
  double raw_length = 0.0;    // m, of raw_points
  double raw_cost = 0.0;      // the A* cost of the grid path (m, weighted)
  Vec2 start = Vec2::Zero();  // the start as planned from (moved when snapped)
  Vec2 goal = Vec2::Zero();   // the goal as planned to (moved when snapped)
  bool start_snapped = false;
  bool goal_snapped = false;
  int expanded_cells = 0;  // search work, for benchmarks (goal field: 0 when the field was reused)
};

class GlobalPlanner {
 public:
  // The grid is inflated by the robot's radius. The field must outlive the
  // planner. Throws sim::ConfigError (a std::invalid_argument) for a
  // parameter its field list refuses, or a robot sim::checkRobotDescription
  // refuses.
  GlobalPlanner(const sim::DistanceField& field, const GlobalPlannerConfig& config,
                const sim::RobotDescription& robot);

  // Reuses the search's memory between calls, so one planner must not plan
  // from two threads at once (each episode has its own).
  GlobalPath plan(const Vec2& start, const Vec2& goal) const;

  const InflatedGrid& inflatedGrid() const { return grid_; }
  const GlobalPlannerConfig& config() const { return config_; }
  const sim::RobotDescription& robot() const { return robot_; }

 private:
  GlobalPlannerConfig config_;
  sim::RobotDescription robot_;
  InflatedGrid grid_;
  mutable GridSearch search_;  // the A* nodes, kept between plans, or the goal field
  mutable int field_goal_cell_ = -1;  // the goal field's source; -1 before the first
  mutable sim::NearestSquareCache walls_;  // the shortcut's wall-cost look-ups, kept between plans
};

}  // namespace lookout::planner
