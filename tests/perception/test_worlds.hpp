#pragma once
// Small hand-built worlds for the perception tests: grids of 0.1 m cells whose
// walls are axis-aligned rectangles on cell boundaries, so that every range
// and clearance in them can be worked out on paper; and the repository's
// floor plans (tests/fixtures/maps/, drawn by its draw_maps.py).

#include <string>
#include <vector>

#include "lookout/sim/config_error.hpp"
#include "lookout/sim/occupancy_grid.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::perception::test_worlds {

constexpr double kCell = 0.1;  // m

// A free grid of width_m x height_m at the origin, with a one-cell border wall.
sim::OccupancyGrid walledGrid(double width_m, double height_m);

// Marks occupied the cells of [x0, x1) x [y0, y1) (metres, multiples of kCell).
void fillRect(sim::OccupancyGrid& grid, double x0, double y0, double x1, double y1);

// The YAML file of a floor plan in tests/fixtures/maps/, e.g. "two_rooms".
std::string testMapPath(const std::string& name);

// All four of them: two_rooms, offices (origin offset, unknown outside,
// one-cell walls), l_corridor (negated, own thresholds), pillar_hall (round
// pillars, a one-cell diagonal wall, 2.5 cm cells). Listed, not searched for:
// a missing one fails to load instead of being left out.
std::vector<std::string> testMapPaths();

// A point drawn uniformly over the grid's extent (which starts at its origin).
sim::Vec2 randomPointOn(const sim::OccupancyGrid& grid, sim::Rng& rng);

// The field of the sim::ConfigError that building a Detector from `config`
// throws ("lidar.rays"), "" when it accepts the config.
template <class Detector, class Config>
std::string refusedField(const Config& config) {
  try {
    const Detector built(config);
  } catch (const sim::ConfigError& e) {
    return e.field();
  }
  return "";
}

}  // namespace lookout::perception::test_worlds
