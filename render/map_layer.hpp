#pragma once
// The static map as one GL texture: free, occupied and unknown cells in their
// colours, uploaded once per episode (map cells do not change), then drawn as
// a single textured quad under whatever camera is in use.

#include "lookout/render/camera.hpp"
#include "lookout/render/image.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::render {

struct MapColors {
  Color free{1.0f, 1.0f, 1.0f, 1.0f};
  Color occupied{0.42f, 0.42f, 0.45f, 1.0f};
  Color unknown{0.72f, 0.72f, 0.72f, 1.0f};
};

// One RGBA texel per cell, row 0 = cell row cy = 0 (the bottom of the map).
Image mapTexels(const sim::OccupancyGrid& grid, const MapColors& colors);

// The world box a grid covers.
WorldBox gridBox(const sim::OccupancyGrid& grid);

class MapLayer {
 public:
  // Needs the GL context that will draw it to be current (any frame begun
  // on it). Throws std::runtime_error when the grid exceeds the GL's
  // texture size limit.
  MapLayer(const sim::OccupancyGrid& grid, const MapColors& colors);
  ~MapLayer();
  MapLayer(const MapLayer&) = delete;
  MapLayer& operator=(const MapLayer&) = delete;

  void draw(const Camera& camera) const;
  const WorldBox& box() const { return box_; }

 private:
  unsigned texture_ = 0;
  WorldBox box_;
};

}  // namespace lookout::render
