#pragma once
// Loading and validating scenario files. Every problem is a sim::InputError
// naming the file, the line and the key: unknown keys, wrong types, values out
// of range, missing files, a robot or human starting inside a wall.

#include <string>
#include <vector>

#include "scenarios/scenario.hpp"
#include "sim/distance_field.hpp"
#include "sim/occupancy_grid.hpp"

namespace lookout::scenarios {

// Parses the file into a Scenario (map files are resolved, not yet loaded).
Scenario loadScenario(const std::string& path);

// The static world of a scenario: the grid used for sensing, clearance and
// drawing (map file and walls together), and the parts Box2D needs.
struct StaticMap {
  sim::OccupancyGrid grid;               // map file cells + rasterized walls
  sim::OccupancyGrid map_file_grid;      // map file cells only (empty for walls only)
  std::vector<sim::Polygon> wall_polygons;
};

// Loads the map file (errors name it) and rasterizes the walls.
StaticMap buildStaticMap(const Scenario& scenario);

// Checks what can only be checked on the map: the robot's start and goal, and
// each human's start and waypoints, must leave the disc clear of walls and
// lie on the map.
void validatePlacement(const Scenario& scenario, const sim::DistanceField& field);

}  // namespace lookout::scenarios
