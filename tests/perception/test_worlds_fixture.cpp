// Helpers behind test_worlds.hpp.

#include "test_worlds.hpp"

#include <cmath>

namespace lookout::perception::test_worlds {

sim::OccupancyGrid walledGrid(double width_m, double height_m) {
  const int w = static_cast<int>(std::lround(width_m / kCell));
  const int h = static_cast<int>(std::lround(height_m / kCell));
  sim::OccupancyGrid grid(w, h, kCell, sim::Vec2::Zero(), sim::Cell::Free);
  fillRect(grid, 0.0, 0.0, width_m, kCell);
  fillRect(grid, 0.0, height_m - kCell, width_m, height_m);
  fillRect(grid, 0.0, 0.0, kCell, height_m);
  fillRect(grid, width_m - kCell, 0.0, width_m, height_m);
  return grid;
}

void fillRect(sim::OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  const int cx0 = static_cast<int>(std::lround(x0 / kCell));
  const int cy0 = static_cast<int>(std::lround(y0 / kCell));
  const int cx1 = static_cast<int>(std::lround(x1 / kCell));
  const int cy1 = static_cast<int>(std::lround(y1 / kCell));
  for (int cy = cy0; cy < cy1; ++cy) {
    for (int cx = cx0; cx < cx1; ++cx) {
      if (grid.inBounds(cx, cy)) grid.set(cx, cy, sim::Cell::Occupied);
    }
  }
}

std::string testMapPath(const std::string& name) { return std::string(LOOKOUT_TEST_MAPS_DIR) + "/" + name + ".yaml"; }

std::vector<std::string> testMapPaths() {
  std::vector<std::string> paths;
  for (const char* name : {"two_rooms", "offices", "l_corridor", "pillar_hall"}) paths.push_back(testMapPath(name));
  return paths;
}

sim::Vec2 randomPointOn(const sim::OccupancyGrid& grid, sim::Rng& rng) {
  const double x = rng.uniform(0.0, grid.widthMeters());  // x drawn first, whatever the compiler
  const double y = rng.uniform(0.0, grid.heightMeters());
  return grid.origin() + sim::Vec2(x, y);
}

}  // namespace lookout::perception::test_worlds
