#pragma once
// The shared floor plans (../shared/maps) as benchmarks use them: the grid,
// its distance field, its grid ray caster, and 64 seeded random poses where a
// 0.34 m robot fits (the same poses for every benchmark of a map). Loaded once
// per map and kept for the program's life.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lookout/perception/grid_ray_caster.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/occupancy_grid.hpp"
#include "lookout/sim/rng.hpp"
#include "lookout/sim/ros_map.hpp"

namespace lookout::bench {

struct SharedMap {
  sim::OccupancyGrid grid;
  sim::DistanceField field;
  perception::GridRayCaster caster;
  std::vector<sim::Pose2> poses;
};

inline const SharedMap& sharedMap(const std::string& name) {
  static std::vector<std::pair<std::string, std::unique_ptr<SharedMap>>> cache;
  for (const auto& [loaded, map] : cache) {
    if (loaded == name) return *map;
  }
  auto map = std::make_unique<SharedMap>();
  map->grid = sim::loadRosMap(std::string(LOOKOUT_SHARED_DIR) + "/maps/" + name + ".yaml");
  map->field = sim::DistanceField(map->grid);
  map->caster = perception::GridRayCaster(map->grid);
  sim::Rng rng(17);
  while (map->poses.size() < 64) {
    const sim::Pose2 p{rng.uniform(0.0, map->grid.widthMeters()), rng.uniform(0.0, map->grid.heightMeters()),
                       rng.uniform(-sim::kPi, sim::kPi)};
    if (map->field.clearance(p.position()) >= 0.34) map->poses.push_back(p);
  }
  cache.emplace_back(name, std::move(map));
  return *cache.back().second;
}

}  // namespace lookout::bench
