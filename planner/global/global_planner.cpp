// Global planner: snap the ends onto the inflated grid, A*, turn the cell path
// into points, shorten by line of sight, resample.

#include "lookout/planner/global/global_planner.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "lookout/planner/global/grid_search.hpp"
#include "lookout/planner/global/path_shortcut.hpp"
#include "lookout/planner/polyline.hpp"
#include "lookout/sim/field_checks.hpp"

namespace lookout::planner {

namespace {

std::string describe(const char* what, const Vec2& p) {
  char text[96];
  std::snprintf(text, sizeof(text), "%s (%.2f, %.2f)", what, p.x(), p.y());
  return text;
}

// The inflation of a checked config and robot: the checks run before the
// grid is built, whose own checks are then preconditions.
InflationConfig inflationOf(const GlobalPlannerConfig& config, const sim::RobotDescription& robot) {
  sim::checkFields(globalPlannerFields(), config);
  sim::checkRobotDescription(robot);
  InflationConfig inflation;
  inflation.robot_radius = robot.radius;
  inflation.cost_distance = config.cost_distance;
  inflation.cost_weight = config.cost_weight;
  return inflation;
}

// The cell to plan from for point p: its own cell when traversable, else the
// traversable cell whose centre is nearest to p within snap_radius; -1 if none.
int snapCell(const InflatedGrid& grid, const Vec2& p, double snap_radius, bool* snapped) {
  const sim::CellIndex cell = grid.grid().cellOf(p);
  *snapped = false;
  if (grid.traversable(cell.x(), cell.y())) return grid.index(cell.x(), cell.y());

  const int reach = static_cast<int>(std::ceil(snap_radius / grid.resolution()));
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int cy = cell.y() - reach; cy <= cell.y() + reach; ++cy) {
    for (int cx = cell.x() - reach; cx <= cell.x() + reach; ++cx) {
      if (!grid.traversable(cx, cy)) continue;
      const double d = (grid.grid().cellCenter(cx, cy) - p).norm();
      if (d <= snap_radius && d < best_distance) {
        best = grid.index(cx, cy);
        best_distance = d;
      }
    }
  }
  *snapped = best >= 0;
  return best;
}

std::string noCellReason(const InflatedGrid& grid, const char* what, const Vec2& p, double robot_radius,
                         const GlobalPlannerConfig& config) {
  if (!grid.grid().contains(p)) return describe(what, p) + " is outside the map";
  char text[160];
  std::snprintf(text, sizeof(text),
                " is inside the walls inflated by the robot radius %.2f m, and no free cell "
                "lies within %.2f m",
                robot_radius, config.snap_radius);
  return describe(what, p) + text;
}

// The start, the centres of the cells where the grid path turns, the goal.
std::vector<Vec2> turningPoints(const InflatedGrid& grid, const std::vector<int>& cells,
                                const Vec2& start, const Vec2& goal) {
  const int width = grid.width();
  auto centre = [&](int cell) { return grid.grid().cellCenter(cell % width, cell / width); };
  std::vector<Vec2> points{start};
  auto add = [&points](const Vec2& p) {
    if ((p - points.back()).norm() > 1e-9) points.push_back(p);
  };
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const bool ends = i == 0 || i + 1 == cells.size();
    if (ends || cells[i] - cells[i - 1] != cells[i + 1] - cells[i]) add(centre(cells[i]));
  }
  add(goal);
  return points;
}

}  // namespace

const sim::NameTable<GlobalSearch>& globalSearchNames() {
  static const sim::NameTable<GlobalSearch> table = {{GlobalSearch::AStar, "astar"},
                                                     {GlobalSearch::GoalField, "goal_field"}};
  return table;
}

const sim::FieldListOf<GlobalPlannerConfig>& globalPlannerFields() {
  using C = GlobalPlannerConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("The global path: A* on the grid inflated by the robot's radius, with a wall cost.");
    l.choice("search", &C::search, globalSearchNames())
        .means("astar: A* from the robot at every plan; goal_field: one Dijkstra from the goal, then every "
               "plan follows it down (least cost either way, ties may differ; on hospital_section "
               "an episode's 58 replans cost 1.4 ms each against A*'s 4.1 ms; the library's 760 runs with "
               "goal_field and replan_stray_distance 0.5 gave the same distances, collisions and times "
               "within the seeds' spread: README)")
        .from(sim::FieldSource::Measured, "bench/planner_global_bench.cpp");
    l.number("cost_distance", &C::cost_distance, sim::between(0.0, 10.0)).unitIs("m")
        .means("beyond this clearance a step costs no extra");
    l.number("cost_weight", &C::cost_weight, sim::between(0.0, 1000.0))
        .means("extra step-cost factor at zero clearance, falling linearly to 0 at cost_distance");
    l.number("snap_radius", &C::snap_radius, sim::between(0.0, 10.0)).unitIs("m")
        .means("a start or goal inside the inflated walls moves this far at most to a free cell");
    l.boolean("shortcut", &C::shortcut).means("shorten the A* path by line of sight");
    l.number("resample_step", &C::resample_step, sim::between(0.0, 10.0)).unitIs("m")
        .means("the largest spacing of the output points; 0: no resampling");
    l.number("replan_stray_distance", &C::replan_stray_distance, sim::between(0.0, 10000.0)).unitIs("m")
        .means("0: replan at every planner.replan_period (the map the path is planned on does not change "
               "in an episode); > 0: at those times replan only when the robot is farther than this from "
               "the path ahead, or replan_safety_period has passed since the last plan")
        .from(sim::FieldSource::Measured, "the library sweep, README");
    l.number("replan_safety_period", &C::replan_safety_period, sim::aboveUpTo(0.0, 3600.0)).unitIs("s")
        .means("with replan_stray_distance > 0: the longest time between two plans");
    return l;
  }();
  return list;
}

GlobalPlanner::GlobalPlanner(const sim::DistanceField& field, const GlobalPlannerConfig& config,
                             const sim::RobotDescription& robot)
    : config_(config), robot_(robot), grid_(field, inflationOf(config, robot)), walls_(&field) {}

GlobalPath GlobalPlanner::plan(const Vec2& start, const Vec2& goal) const {
  GlobalPath path;
  if (grid_.width() <= 0 || grid_.height() <= 0) {
    path.reason = "the map is empty";
    return path;
  }
  if (!start.allFinite() || !goal.allFinite()) {
    path.reason = "the start or the goal is not a finite point";
    return path;
  }

  // Both ends onto traversable cells.
  const int start_cell = snapCell(grid_, start, config_.snap_radius, &path.start_snapped);
  if (start_cell < 0) {
    path.reason = noCellReason(grid_, "start", start, robot_.radius, config_);
    return path;
  }
  const int goal_cell = snapCell(grid_, goal, config_.snap_radius, &path.goal_snapped);
  if (goal_cell < 0) {
    path.reason = noCellReason(grid_, "goal", goal, robot_.radius, config_);
    return path;
  }
  const int width = grid_.width();
  path.start =
      path.start_snapped ? grid_.grid().cellCenter(start_cell % width, start_cell / width) : start;
  path.goal =
      path.goal_snapped ? grid_.grid().cellCenter(goal_cell % width, goal_cell / width) : goal;

  // A* on the cells, or down the goal field (searched when the goal moved).
  GridSearchResult search;
  if (config_.search == GlobalSearch::AStar) {
    search = search_.search(grid_, start_cell, goal_cell);
  } else {
    if (goal_cell != field_goal_cell_) {
      search.expanded = search_.searchAll(grid_, goal_cell);
      field_goal_cell_ = goal_cell;
    }
    const int expanded = search.expanded;
    search = search_.pathTo(start_cell);
    search.expanded = expanded;
  }
  path.expanded_cells = search.expanded;
  if (!search.found) {
    path.reason = describe("the goal", path.goal) + " cannot be reached from " +
                  describe("the start", path.start) + " on the inflated grid (" +
                  std::to_string(search.expanded) + " cells searched)";
    return path;
  }

  // Points: grid path, shortened, resampled.
  path.found = true;
  path.raw_cost = search.cost;
  path.raw_points = turningPoints(grid_, search.cells, path.start, path.goal);
  path.raw_length = polylineLength(path.raw_points);
  const std::vector<Vec2> shortened =
      config_.shortcut ? shortcutPath(path.raw_points, grid_, &walls_) : path.raw_points;
  path.points =
      config_.resample_step > 0.0 ? resamplePolyline(shortened, config_.resample_step) : shortened;
  if (path.points.size() == 1) path.points.push_back(path.points.front());  // start == goal
  path.length = polylineLength(path.points);
  return path;
}

}  // namespace lookout::planner
