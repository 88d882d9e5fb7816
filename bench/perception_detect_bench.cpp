// The whole detection step on the shared floor plans, one core: map scan,
// corners, Algorithm 1 and the passage test at one pose (what `lookout detect`
// runs; target: at most 200 us), and the full control step of perception
// (both scans, the tracker with 10 humans, both detectors). Each run cycles
// through 64 random poses where a 0.34 m robot fits.

#include <benchmark/benchmark.h>

#include "shared_maps.hpp"

#include <memory>
#include <string>
#include <vector>

#include "lookout/perception/perception.hpp"
#include "lookout/sim/ros_map.hpp"

namespace {

using namespace lookout;
using perception::HumanCircle;
using perception::Perception;
using sim::Pose2;
using sim::Vec2;

using Map = bench::SharedMap;
const Map& loadMap(const std::string& name) { return bench::sharedMap(name); }

void detectionStep(benchmark::State& state, const std::string& name) {
  const Map& map = loadMap(name);
  const Perception perception(perception::PerceptionConfig{}, map.field);
  std::size_t k = 0;
  double corners = 0.0;
  double humans = 0.0;
  for (auto _ : state) {
    auto result = perception.detect(map.poses[k++ % map.poses.size()]);
    corners += result.corners.size();
    humans += result.invisible_humans.size();
    benchmark::DoNotOptimize(result.passage.kind);
  }
  state.counters["corners"] = benchmark::Counter(corners, benchmark::Counter::kAvgIterations);
  state.counters["invisible_humans"] = benchmark::Counter(humans, benchmark::Counter::kAvgIterations);
}

void controlStepTenHumans(benchmark::State& state, const std::string& name) {
  const Map& map = loadMap(name);
  Perception perception(perception::PerceptionConfig{}, map.field);
  sim::Rng rng(5);
  std::vector<HumanCircle> crowd;
  while (crowd.size() < 10) {
    const Vec2 p = map.poses[0].position() + Vec2(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
    if (map.field.clearance(p) >= 0.3 && (p - map.poses[0].position()).norm() > 0.7) {
      crowd.push_back(HumanCircle{p, 0.3, static_cast<int>(crowd.size())});
    }
  }
  std::size_t k = 0;
  for (auto _ : state) {
    auto result = perception.update(0.1 * k, map.poses[k % map.poses.size()], crowd, rng);
    ++k;
    benchmark::DoNotOptimize(result.passage.kind);
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const std::string name : {"hospital_section", "autolab", "cave", "simple_rooms"}) {
    benchmark::RegisterBenchmark(("DetectionStep/" + name).c_str(), detectionStep, name)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("PerceptionUpdate/10humans/" + name).c_str(), controlStepTenHumans, name)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
