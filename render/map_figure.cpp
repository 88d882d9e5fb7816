// The map under a figure's tracks (see map_figure.hpp).

#include "lookout/render/map_figure.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::render {

MapArea mapArea(const WorldBox& box, double left, double top, double data_width, double max_height) {
  MapArea area;
  area.box = box;
  const double scale = std::min(data_width / box.width(), max_height / box.height());
  const double w = box.width() * scale, h = box.height() * scale;
  area.frame.min_px = {left, top};
  area.frame.max_px = {left + w, top + h};
  area.frame.x_lo = box.min.x();
  area.frame.x_hi = box.max.x();
  area.frame.y_lo = box.min.y();
  area.frame.y_hi = box.max.y();
  area.camera = Camera::at(box.center(), {left + 0.5 * w, top + 0.5 * h}, scale, static_cast<int>(std::ceil(left + w)),
                           static_cast<int>(std::ceil(top + h)));
  area.x_ticks = niceTicks(box.min.x(), box.max.x(), std::max(3, static_cast<int>(w / 90.0)));
  area.y_ticks = niceTicks(box.min.y(), box.max.y(), std::max(3, static_cast<int>(h / 70.0)));
  return area;
}

void drawMap(Canvas& canvas, const MapArea& area, const sim::OccupancyGrid* grid,
             const std::vector<sim::Polygon>& walls, const MapFigureColors& colors) {
  canvas.clip(area.frame.box());
  canvas.rect(area.frame.min_px, area.frame.max_px, colors.cells.free);
  if (grid && grid->width() > 0 && grid->height() > 0) {
    // mapTexels' row 0 is the map's bottom row; the figure's is its top.
    const Image texels = mapTexels(*grid, colors.cells);
    Image flipped(texels.width, texels.height);
    for (int y = 0; y < texels.height; ++y) {
      std::copy_n(texels.pixel(0, texels.height - 1 - y), 4 * texels.width, flipped.pixel(0, y));
    }
    const WorldBox g = gridBox(*grid);
    const Vec2 a = area.camera.toPixel({g.min.x(), g.max.y()}), b = area.camera.toPixel({g.max.x(), g.min.y()});
    canvas.image(flipped, Box{a, b});
  }
  for (const auto& wall : walls) {
    std::vector<Vec2> corners;
    for (const auto& p : wall.points) corners.push_back(area.camera.toPixel(p));
    canvas.polygon(corners, colors.wall);
  }
  canvas.unclip();
}

void drawMapAxes(Canvas& canvas, const MapArea& area, double font_px, const Color& color) {
  drawAxes(canvas, area.frame, area.x_ticks, area.y_ticks, AxisLabels{"x [m]", "y [m]"}, font_px, color);
}

}  // namespace lookout::render
