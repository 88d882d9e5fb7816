// The distance field on a real floor plan (hospital_section, 1086 x 443
// cells): building it once per map, and clearance queries at random free
// points and at points near walls (where the planner asks most).

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/rng.hpp"
#include "lookout/sim/ros_map.hpp"

namespace {

using lookout::sim::Cell;
using lookout::sim::DistanceField;
using lookout::sim::OccupancyGrid;
using lookout::sim::Rng;
using lookout::sim::Vec2;

const OccupancyGrid& hospital() {
  static const OccupancyGrid grid =
      lookout::sim::loadRosMap(std::string(LOOKOUT_SHARED_DIR) + "/maps/hospital_section.yaml");
  return grid;
}

// Random points in free cells, and those of them within max_clearance of a wall.
std::vector<Vec2> freePoints(const DistanceField& field, double max_clearance, int count) {
  const OccupancyGrid& grid = field.grid();
  Rng rng(1);
  std::vector<Vec2> points;
  while (static_cast<int>(points.size()) < count) {
    const Vec2 p = grid.origin() + Vec2(rng.uniform(0, grid.widthMeters()), rng.uniform(0, grid.heightMeters()));
    const auto c = grid.cellOf(p);
    if (!grid.inBounds(c.x(), c.y()) || grid.at(c.x(), c.y()) != Cell::Free) continue;
    if (field.clearance(p) <= max_clearance) points.push_back(p);
  }
  return points;
}

void BM_BuildDistanceField(benchmark::State& state) {
  const OccupancyGrid& grid = hospital();
  for (auto _ : state) {
    DistanceField field(grid);
    benchmark::DoNotOptimize(field);
  }
  state.counters["cells"] = grid.width() * grid.height();
}
BENCHMARK(BM_BuildDistanceField)->Unit(benchmark::kMillisecond);

void clearanceQueries(benchmark::State& state, double max_clearance) {
  const DistanceField field(hospital());
  const std::vector<Vec2> points = freePoints(field, max_clearance, 4096);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.clearance(points[i++ & 4095]));
  }
}

void BM_ClearanceAnyFreePoint(benchmark::State& state) { clearanceQueries(state, 1e9); }
BENCHMARK(BM_ClearanceAnyFreePoint);

void BM_ClearanceWithinHalfMetre(benchmark::State& state) { clearanceQueries(state, 0.5); }
BENCHMARK(BM_ClearanceWithinHalfMetre);

void BM_CellDistance(benchmark::State& state) {
  const DistanceField field(hospital());
  Rng rng(2);
  std::vector<std::pair<int, int>> cells(4096);
  for (auto& c : cells) c = {int(rng.below(field.grid().width())), int(rng.below(field.grid().height()))};
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& c = cells[i++ & 4095];
    benchmark::DoNotOptimize(field.cellDistance(c.first, c.second));
  }
}
BENCHMARK(BM_CellDistance);

void BM_LoadHospitalMap(benchmark::State& state) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        lookout::sim::loadRosMap(std::string(LOOKOUT_SHARED_DIR) + "/maps/hospital_section.yaml"));
  }
}
BENCHMARK(BM_LoadHospitalMap)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
