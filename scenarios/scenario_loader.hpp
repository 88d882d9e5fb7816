#pragma once
// Loading and validating scenario files. Every problem is a sim::InputError
// naming the file, the line and the key: unknown keys, wrong types, values out
// of range, missing files, a robot or human starting inside a wall.

#include <string>
#include <vector>

#include "lookout/scenarios/scenario.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::scenarios {

// Parses the file into a Scenario (map files are resolved, not yet loaded).
Scenario loadScenario(const std::string& path);

// One value set over the file's own: `key` is dotted from the top
// ("planner.teb.invisible_human.weight"), `value` is YAML ("2", "[1, 2]",
// "none"), `file` and `line` say where the override was written (a sweep
// file, or "--grid" with line 0), for the errors it causes.
struct Override {
  std::string key;
  std::string value;
  std::string file;
  int line = 0;
};

// The file with the overrides applied in order, then parsed and checked as
// any scenario file: an override that breaks a rule is reported where the
// override was written, naming the scenario.
Scenario loadScenario(const std::string& path, const std::vector<Override>& overrides);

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
// lie on the map; no two of the robot and the humans may start overlapping.
void validatePlacement(const Scenario& scenario, const sim::DistanceField& field);

}  // namespace lookout::scenarios
