// Helpers behind test_worlds.hpp.

#include "test_worlds.hpp"

#include <cmath>
#include <fstream>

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

std::vector<std::string> sharedMapPaths() {
  std::vector<std::string> paths;
  for (const char* name : {"autolab", "cave", "hospital_section", "simple_rooms"}) {
    const std::string path = std::string(LOOKOUT_SHARED_DIR) + "/maps/" + name + ".yaml";
    if (std::ifstream(path).good()) paths.push_back(path);
  }
  return paths;
}

}  // namespace lookout::perception::test_worlds
