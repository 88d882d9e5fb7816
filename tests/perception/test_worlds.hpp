#pragma once
// Small hand-built worlds for the perception tests: grids of 0.1 m cells whose
// walls are axis-aligned rectangles on cell boundaries, so that every range
// and clearance in them can be worked out on paper.

#include <string>
#include <vector>

#include "sim/config_error.hpp"
#include "sim/occupancy_grid.hpp"

namespace lookout::perception::test_worlds {

constexpr double kCell = 0.1;  // m

// A free grid of width_m x height_m at the origin, with a one-cell border wall.
sim::OccupancyGrid walledGrid(double width_m, double height_m);

// Marks occupied the cells of [x0, x1) x [y0, y1) (metres, multiples of kCell).
void fillRect(sim::OccupancyGrid& grid, double x0, double y0, double x1, double y1);

// The four shared floor-plan maps (../shared/maps/*.yaml) that exist.
std::vector<std::string> sharedMapPaths();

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
