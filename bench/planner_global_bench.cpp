// Global planner speed on a real floor plan: hospital_section (1086 x 443
// cells of 3.75 cm, ../shared/maps), robot radius 0.34 m. The inflated grid is
// built once per map; plan() runs once per episode (and on replanning).
// Replan/<search>: an episode's replans, once a second at 0.7 m/s along the
// corridor (56 starts 0.7 m apart on the first path, the goal fixed), with
// A* at every plan or the goal field searched at the first.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "lookout/planner/global/global_planner.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/ros_map.hpp"
#include "thread_time.hpp"

namespace {

using lookout::planner::GlobalPath;
using lookout::planner::GlobalPlanner;
using lookout::sim::Vec2;

const lookout::sim::DistanceField& hospitalField() {
  static const lookout::sim::DistanceField field(
      lookout::sim::loadRosMap(std::string(LOOKOUT_SHARED_DIR) + "/maps/hospital_section.yaml"));
  return field;
}

const GlobalPlanner& hospitalPlanner() {
  static const GlobalPlanner planner(hospitalField(), {}, lookout::sim::RobotDescription{});
  return planner;
}

void BM_InflatedGridBuild(benchmark::State& state) {
  const lookout::sim::DistanceField& field = hospitalField();
  for (auto _ : state) {
    GlobalPlanner planner(field, {}, lookout::sim::RobotDescription{});
    benchmark::DoNotOptimize(&planner);
  }
}
BENCHMARK(BM_InflatedGridBuild)->Unit(benchmark::kMillisecond);

// One plan between two points; counters report the path and the A* work.
void planBetween(benchmark::State& state, Vec2 start, Vec2 goal) {
  const GlobalPlanner& planner = hospitalPlanner();
  GlobalPath path;
  for (auto _ : state) {
    path = planner.plan(start, goal);
    benchmark::DoNotOptimize(path.points.data());
  }
  state.counters["found"] = path.found ? 1 : 0;
  state.counters["length_m"] = path.length;
  state.counters["expanded"] = path.expanded_cells;
}

// The long corridor, end to end (about 39 m).
BENCHMARK_CAPTURE(planBetween, corridor, Vec2(1.5, 11.0), Vec2(40.0, 11.0))
    ->Unit(benchmark::kMillisecond);
// Upper-left room to a lower-right room, across the map.
BENCHMARK_CAPTURE(planBetween, across, Vec2(2.0, 14.0), Vec2(37.0, 5.0))
    ->Unit(benchmark::kMillisecond);
// Between two rooms in the middle.
BENCHMARK_CAPTURE(planBetween, rooms, Vec2(14.0, 15.0), Vec2(24.0, 6.0))
    ->Unit(benchmark::kMillisecond);
// A goal in another component: A* searches all 212k reachable cells, the worst case.
BENCHMARK_CAPTURE(planBetween, unreachable, Vec2(2.0, 14.0), Vec2(39.0, 1.5))
    ->Unit(benchmark::kMillisecond);

// The goal field's first plan: one Dijkstra over all 212k reachable cells
// (two goals one cell apart, alternately, so that every plan searches).
void GoalFieldSearch(benchmark::State& state) {
  lookout::planner::GlobalPlannerConfig config;
  config.search = lookout::planner::GlobalSearch::GoalField;
  const GlobalPlanner planner(hospitalField(), config, lookout::sim::RobotDescription{});
  GlobalPath path;
  int i = 0;
  for (auto _ : state) {
    path = planner.plan(Vec2(1.5, 11.0), Vec2(40.0 + 0.0375 * (i++ % 2), 11.0));
    benchmark::DoNotOptimize(path.points.data());
  }
  state.counters["expanded"] = path.expanded_cells;
  state.counters["length_m"] = path.length;
}
BENCHMARK(GoalFieldSearch)->Unit(benchmark::kMillisecond);

void Replan(benchmark::State& state, lookout::planner::GlobalSearch search) {
  lookout::planner::GlobalPlannerConfig config;
  config.search = search;
  const Vec2 goal(40.0, 11.0);
  const GlobalPath first = GlobalPlanner(hospitalField(), config, lookout::sim::RobotDescription{})
                               .plan(Vec2(1.5, 11.0), goal);
  std::vector<Vec2> starts;
  for (std::size_t i = 0; i < first.points.size(); i += 7) starts.push_back(first.points[i]);  // 0.7 m apart
  double expanded = 0.0;
  double cpu = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    const GlobalPlanner planner(hospitalField(), config, lookout::sim::RobotDescription{});
    state.ResumeTiming();
    const double begin = lookout::bench::threadSeconds();
    for (const Vec2& start : starts) {
      const GlobalPath path = planner.plan(start, goal);
      expanded += path.expanded_cells;
      benchmark::DoNotOptimize(path.points.data());
    }
    cpu += lookout::bench::threadSeconds() - begin;
  }
  const double plans = static_cast<double>(starts.size()) * static_cast<double>(state.iterations());
  state.counters["plans"] = static_cast<double>(starts.size());
  state.counters["expanded_per_plan"] = expanded / plans;
  state.counters["cpu_ms_per_plan"] = 1000.0 * cpu / plans;
}
BENCHMARK_CAPTURE(Replan, astar, lookout::planner::GlobalSearch::AStar)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Replan, goal_field, lookout::planner::GlobalSearch::GoalField)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
