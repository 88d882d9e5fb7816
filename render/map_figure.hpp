#pragma once
// The map as a figure's background: the data area sized to the map's aspect,
// the occupancy grid as an image, the walls as exact polygons, and axes in
// metres. path.png and `lookout plot` draw their tracks over it.

#include <vector>

#include "lookout/render/camera.hpp"
#include "lookout/render/canvas.hpp"
#include "lookout/render/map_layer.hpp"
#include "lookout/render/plot_axes.hpp"
#include "lookout/sim/geometry.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::render {

struct MapArea {
  WorldBox box;       // what is shown, metres
  PlotFrame frame;    // the data area, figure units
  Camera camera;      // metres -> figure units
  Ticks x_ticks, y_ticks;
};

// The data area at (left, top), data_width wide, its height from the box's
// aspect but at most max_height (then narrower).
MapArea mapArea(const WorldBox& box, double left, double top, double data_width, double max_height);

struct MapFigureColors {
  MapColors cells;
  Color wall{0.22f, 0.22f, 0.26f, 1.0f};
  Color axes{0.1f, 0.1f, 0.1f, 1.0f};
};

// Grid (may be null) and walls inside the data area, clipped to it.
void drawMap(Canvas& canvas, const MapArea& area, const sim::OccupancyGrid* grid,
             const std::vector<sim::Polygon>& walls, const MapFigureColors& colors);
// The frame and the axes in metres (after the tracks, so they stay on top).
void drawMapAxes(Canvas& canvas, const MapArea& area, double font_px, const Color& color);

}  // namespace lookout::render
