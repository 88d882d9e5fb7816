// Planning time per control cycle of the band planner (profile
// cohan-invisible), on one core, in a moving scene: the robot drives a 12 m
// corridor with side openings, 3 visible humans walk (one towards it, one
// across, one ahead), 4 invisible humans sit at the openings' corners. Each
// benchmark iteration is one cycle: plan, then drive the command 0.1 s
// through sim::DiffDrive, so every cycle is warm-started as in an episode.
// Counters: median_ms and p99_ms of the cycles (thread CPU time, so that
// other work on the machine does not count), poses (mean band size),
// evals (mean cost evaluations per cycle, all solves), cost (mean final cost).
//   Cycle/<lookahead>: the default planner, lookahead 3 m (~15 poses) and
//     6 m (~30 poses, the case).
//   Algorithms/<name>: NLopt's gradient algorithms at 6 m, same budget.
//   Storage/<m>: L-BFGS vector storage.
//   Crowd/<n>: the default planner with n visible humans instead of the three,
//     spread over the corridor ahead and walking both ways (issue 11's
//     crowd case: 20 people in view).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <vector>

#include "lookout/planner/polyline.hpp"
#include "lookout/planner/band/teb_planner.hpp"
#include "lookout/sim/diff_drive.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace {

using namespace lookout;
using namespace lookout::planner;

// A 14 x 4 m corridor (walls at y = 0.5 and 3.5) with two openings in the
// upper wall, x in [4, 5.2] and [9, 10.2].
sim::OccupancyGrid corridor() {
  sim::OccupancyGrid grid(300, 100, 0.05, Vec2(-0.5, -0.5), sim::Cell::Free);
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      const Vec2 c = grid.cellCenter(cx, cy);
      const bool opening = (c.x() > 4.0 && c.x() < 5.2) || (c.x() > 9.0 && c.x() < 10.2);
      if (c.y() < 0.5 || (c.y() > 3.5 && c.y() < 3.7 && !opening)) grid.set(cx, cy, sim::Cell::Occupied);
    }
  }
  return grid;
}

struct Scene {
  sim::DistanceField field{corridor()};
  std::vector<Vec2> path = resamplePolyline({{0.5, 2.0}, {13.0, 2.0}}, 0.1);
  std::vector<PlannedHuman> humans;
  std::vector<InvisibleHuman> invisible;

  // `crowd` > 0: that many humans in place of the three, in rows across the
  // corridor from x = 3 to 12.6, walking along it both ways or across.
  explicit Scene(int crowd = 0) {
    auto human = [](double x, double y, double vx, double vy) {
      PlannedHuman h;
      h.position = {x, y};
      h.velocity = {vx, vy};
      return h;
    };
    humans = {human(9.0, 2.8, -1.0, 0.0), human(6.0, 0.9, 0.0, 0.4), human(3.0, 1.4, 0.6, 0.0)};
    if (crowd > 0) humans.clear();
    for (int i = 0; i < crowd; ++i) {
      const double x = 3.0 + 9.6 * i / crowd;
      const double y = 1.0 + 0.8 * (i % 3);
      const double vx = i % 2 == 0 ? -0.8 : 0.5;
      const double vy = i % 5 == 0 ? 0.3 : 0.0;
      humans.push_back(human(x, y, vx, vy));
    }
    for (const Vec2& p : {Vec2(4.3, 3.95), Vec2(4.9, 3.95), Vec2(9.3, 3.95), Vec2(9.9, 3.95)}) {
      InvisibleHuman h;
      h.position = p;
      invisible.push_back(h);
    }
  }
};

double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// The path from its point nearest the robot on, as the episode gives it.
std::vector<Vec2> ahead(const std::vector<Vec2>& path, const Vec2& robot) {
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if ((path[i] - robot).squaredNorm() < (path[nearest] - robot).squaredNorm()) nearest = i;
  }
  return std::vector<Vec2>(path.begin() + static_cast<long>(nearest), path.end());
}

void runCycles(benchmark::State& state, const TebConfig& given, int crowd = 0) {
  // Patience off: a robot held in the crowd would back away without a solve,
  // which costs next to nothing and would flatter the cycle's figures.
  TebConfig config = given;
  config.patience.enabled = false;
  const Scene scene(crowd);
  std::unique_ptr<TebPlanner> planner;
  sim::DiffDrive drive;
  Pose2 pose;
  double time = 0.0;
  auto restart = [&] {
    planner = std::make_unique<TebPlanner>(config, tebProfile("cohan-invisible"), sim::RobotDescription{});
    drive = sim::DiffDrive();
    pose = {0.5, 2.0, 0.0};
    time = 0.0;
  };
  restart();
  std::vector<double> ms;
  double poses = 0.0, evals = 0.0, cost = 0.0;
  for (auto _ : state) {
    // The scene at this time.
    LocalPlannerInput input;
    input.time = time;
    input.robot = {pose, drive.applied()};
    input.goal = {13.0, 2.0, 0.0};
    const std::vector<Vec2> path = ahead(scene.path, pose.position());
    input.global_path = &path;
    input.field = &scene.field;
    for (PlannedHuman h : scene.humans) {
      h.position += h.velocity * std::fmod(time, 6.0);
      input.humans.push_back(h);
    }
    input.invisible_humans = scene.invisible;

    const double start = threadCpuMs();
    const LocalPlannerOutput out = planner->plan(input);
    ms.push_back(threadCpuMs() - start);
    benchmark::DoNotOptimize(out.command);
    poses += planner->band().size();
    evals += planner->lastCycleEvaluations();
    cost += planner->lastResult().cost;

    // Drive 0.1 s; start over at the end of the corridor.
    drive.command(out.command);
    for (int i = 0; i < 10; ++i) {
      const sim::Twist t = drive.step(0.01);
      pose.x += t.v * 0.01 * std::cos(pose.yaw);
      pose.y += t.v * 0.01 * std::sin(pose.yaw);
      pose.yaw += t.w * 0.01;
    }
    time += 0.1;
    if (pose.x > 12.5 || time > 60.0) restart();
  }
  std::sort(ms.begin(), ms.end());
  const auto n = static_cast<double>(ms.size());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p99_ms"] = ms[std::min(ms.size() - 1, static_cast<std::size_t>(0.99 * n))];
  state.counters["poses"] = poses / n;
  state.counters["evals"] = evals / n;
  state.counters["cost"] = cost / n;
}

void Cycle(benchmark::State& state) {
  TebConfig config;
  config.band.lookahead = static_cast<double>(state.range(0));
  runCycles(state, config);
}
BENCHMARK(Cycle)->Arg(3)->Arg(6)->Iterations(2000)->Unit(benchmark::kMicrosecond);

// The 33-pose case with the invisible-human cost's "stopping" formulation.
void CycleStopping(benchmark::State& state) {
  TebConfig config;
  config.band.lookahead = 6.0;
  config.invisible_human.formulation = planner::InvisibleHumanFormulation::Stopping;
  runCycles(state, config);
}
BENCHMARK(CycleStopping)->Iterations(2000)->Unit(benchmark::kMicrosecond);

void Crowd(benchmark::State& state) {
  const TebConfig config;  // the default planner, as an episode runs it (3 m)
  runCycles(state, config, static_cast<int>(state.range(0)));
}
BENCHMARK(Crowd)->Arg(10)->Arg(20)->Iterations(2000)->Unit(benchmark::kMicrosecond);

void Algorithms(benchmark::State& state, const std::string& algorithm) {
  TebConfig config;
  config.band.lookahead = 6.0;
  config.optimizer.algorithm = algorithm;
  runCycles(state, config);
}
BENCHMARK_CAPTURE(Algorithms, lbfgs, std::string("lbfgs"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Algorithms, tnewton, std::string("tnewton"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Algorithms, var2, std::string("var2"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Algorithms, mma, std::string("mma"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Algorithms, ccsaq, std::string("ccsaq"))->Iterations(2000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(Algorithms, slsqp, std::string("slsqp"))->Iterations(2000)->Unit(benchmark::kMicrosecond);

void Storage(benchmark::State& state) {
  TebConfig config;
  config.band.lookahead = 6.0;
  config.optimizer.lbfgs_storage = static_cast<int>(state.range(0));
  runCycles(state, config);
}
BENCHMARK(Storage)->Arg(3)->Arg(5)->Arg(10)->Arg(20)->Iterations(2000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
