// The lidar on the shared floor plans, one core: the paper's 1081-ray, 7 m
// map scan by the grid caster (target: at most 100 us) beside the same scan
// by Box2D's own ray cast (World::rayCastStatic, one call per ray), and the
// full 721-ray, 10 m scan with 10 humans. Each run cycles through 64 random
// poses where a 0.34 m robot fits.

#include <benchmark/benchmark.h>

#include "shared_maps.hpp"

#include <memory>
#include <string>
#include <vector>

#include "lookout/perception/lidar.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/ros_map.hpp"
#include "lookout/sim/world.hpp"

namespace {

using namespace lookout;
using perception::GridRayCaster;
using perception::HumanCircle;
using perception::Lidar;
using sim::Pose2;
using sim::Vec2;

using Map = bench::SharedMap;
const Map& loadMap(const std::string& name) { return bench::sharedMap(name); }

void mapScanGrid(benchmark::State& state, const std::string& name) {
  const Map& map = loadMap(name);
  const Lidar lidar(perception::mapScanConfig());
  std::size_t k = 0;
  for (auto _ : state) {
    auto scan = lidar.mapScan(map.caster, map.poses[k++ % map.poses.size()]);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
}

void mapScanBox2D(benchmark::State& state, const std::string& name) {
  const Map& map = loadMap(name);
  const sim::World world(sim::WorldConfig{}, map.grid, {});
  const Lidar lidar(perception::mapScanConfig());
  std::vector<double> ranges(lidar.rays());
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose2& pose = map.poses[k++ % map.poses.size()];
    for (int i = 0; i < lidar.rays(); ++i) {
      const double a = pose.yaw + lidar.angleMin() + i * lidar.angleIncrement();
      const Vec2 to = pose.position() + 7.0 * Vec2(std::cos(a), std::sin(a));
      const auto hit = world.rayCastStatic(pose.position(), to);
      ranges[i] = hit ? *hit * 7.0 : 7.0;
    }
    benchmark::DoNotOptimize(ranges.data());
  }
}

void fullScanTenHumans(benchmark::State& state, const std::string& name) {
  const Map& map = loadMap(name);
  const Lidar lidar(perception::LidarConfig{});
  sim::Rng rng(5);
  // Ten humans around each pose, in free space within 5 m.
  std::vector<std::vector<HumanCircle>> crowds;
  for (const Pose2& pose : map.poses) {
    std::vector<HumanCircle> crowd;
    while (crowd.size() < 10) {
      const Vec2 p = pose.position() + Vec2(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
      if (map.field.clearance(p) >= 0.3 && (p - pose.position()).norm() > 0.7) {
        crowd.push_back(HumanCircle{p, 0.3, static_cast<int>(crowd.size())});
      }
    }
    crowds.push_back(crowd);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % map.poses.size();
    auto scan = lidar.fullScan(map.caster, map.poses[i], crowds[i], rng);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  for (const std::string name : {"hospital_section", "autolab", "cave", "simple_rooms"}) {
    benchmark::RegisterBenchmark(("MapScan1081/grid/" + name).c_str(), mapScanGrid, name)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("MapScan1081/box2d/" + name).c_str(), mapScanBox2D, name)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("FullScan721/10humans/" + name).c_str(), fullScanTenHumans, name)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
