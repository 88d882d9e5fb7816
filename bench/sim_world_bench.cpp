// The Box2D world on a real floor plan: building the merged static geometry
// of hospital_section, and stepping one robot and ten humans at 100 Hz
// (the physics share of the real-time factor).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/rng.hpp"
#include "lookout/sim/ros_map.hpp"
#include "lookout/sim/world.hpp"

namespace {

using namespace lookout::sim;

const OccupancyGrid& hospital() {
  static const OccupancyGrid grid = loadRosMap(std::string(LOOKOUT_SHARED_DIR) + "/maps/hospital_section.yaml");
  return grid;
}

void BM_BuildHospitalWorld(benchmark::State& state) {
  int shapes = 0;
  for (auto _ : state) {
    World world({}, hospital(), {});
    shapes = world.staticShapeCount();
    benchmark::DoNotOptimize(shapes);
  }
  state.counters["static_shapes"] = shapes;
  state.counters["blocked_cells"] = [] {
    int n = 0;
    for (Cell c : hospital().cells()) n += c != Cell::Free;
    return n;
  }();
}
BENCHMARK(BM_BuildHospitalWorld)->Unit(benchmark::kMillisecond);

// One physics step with 1 robot and 10 humans walking about in free space
// (placed where the clearance is at least 0.5 m). Real-time factor of the
// physics alone = 0.01 s / time per step.
void BM_StepHospitalWorld(benchmark::State& state) {
  World world({}, hospital(), {});
  const DistanceField field(hospital());
  Rng rng(3);
  auto freeSpot = [&] {
    for (;;) {
      const Vec2 p(rng.uniform(0, hospital().widthMeters()), rng.uniform(0, hospital().heightMeters()));
      if (field.clearance(p) >= 0.5) return p;
    }
  };
  const Vec2 start = freeSpot();
  const BodyId robot = world.addRobot({start.x(), start.y(), 0.0}, 0.34);
  std::vector<BodyId> humans;
  for (int i = 0; i < 10; ++i) humans.push_back(world.addHuman(freeSpot(), 0.3));
  long long steps = 0;
  for (auto _ : state) {
    if (steps % 10 == 0) {  // new velocities at the 10 Hz control rate
      world.setVelocity(robot, Vec2(rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7)), rng.uniform(-1, 1));
      for (BodyId h : humans) world.setVelocity(h, Vec2(rng.uniform(-1.3, 1.3), rng.uniform(-1.3, 1.3)), 0);
    }
    world.step();
    ++steps;
  }
  state.counters["realtime_factor"] = benchmark::Counter(0.01 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepHospitalWorld);

}  // namespace

BENCHMARK_MAIN();
