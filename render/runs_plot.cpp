// Several runs' paths on one map (see runs_plot.hpp).

#include "lookout/render/runs_plot.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/render/colormap.hpp"
#include "lookout/render/figure_file.hpp"
#include "lookout/render/map_layer.hpp"

namespace lookout::render {

namespace {

constexpr double kLeft = 72, kTop = 44, kRight = 24;

WorldBox boxOf(const RunsPlot& plot) {
  bool any = false;
  WorldBox box;
  auto include = [&](const Vec2& p) {
    if (!any) box.min = box.max = p;
    any = true;
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  };
  if (plot.grid && plot.grid->width() > 0) {
    const WorldBox g = gridBox(*plot.grid);
    include(g.min);
    include(g.max);
  }
  for (const auto& wall : plot.walls) for (const auto& p : wall.points) include(p);
  for (const auto& run : plot.runs) {
    for (const auto& p : run.robot) include(p);
    include(run.goal);
  }
  if (box.width() < 1.0 || box.height() < 1.0) {
    box.min -= Vec2(2.5, 2.5);
    box.max += Vec2(2.5, 2.5);
  }
  return box;
}

void draw(Canvas& canvas, const RunsPlot& plot, const RunsLayout& layout, const RunsStyle& style) {
  const Camera& camera = layout.area.camera;
  const Color dark = style.map.axes, white{1, 1, 1, 1};
  canvas.fill(white);
  drawMap(canvas, layout.area, plot.grid, plot.walls, style.map);
  canvas.clip(layout.area.frame.box());
  for (std::size_t r = 0; r < plot.runs.size(); ++r) {
    std::vector<Vec2> points;
    for (const auto& p : plot.runs[r].robot) points.push_back(camera.toPixel(p));
    canvas.polyline(points, style.path_px, categoryColor(r));
  }
  for (std::size_t r = 0; r < plot.runs.size(); ++r) {
    if (plot.runs[r].robot.empty()) continue;
    canvas.square(camera.toPixel(plot.runs[r].robot.front()), 4.5, categoryColor(r), dark);
    canvas.cross(camera.toPixel(plot.runs[r].goal), 6.0, 2.4, dark);
  }
  canvas.unclip();
  drawMapAxes(canvas, layout.area, style.font_px, dark);
  for (std::size_t r = 0; r < layout.legend.size(); ++r) {
    const Box& b = layout.legend[r].swatch;
    const double y = 0.5 * (b.min.y() + b.max.y());
    canvas.line({b.min.x(), y}, {b.max.x(), y}, style.path_px, categoryColor(r));
  }
  drawLegendLabels(canvas, layout.legend, style.font_px, dark);
  canvas.text(layout.area.frame.min_px.x(), kTop - 0.8 * style.font_px, plot.title, 1.2 * style.font_px, dark);
}

}  // namespace

RunsLayout runsLayout(Canvas& canvas, const RunsPlot& plot, const RunsStyle& style) {
  RunsLayout layout;
  layout.width = style.width_px;
  const double data_w = style.width_px - kLeft - kRight;
  layout.area = mapArea(boxOf(plot), kLeft, kTop, data_w, 1.3 * data_w);
  for (const auto& run : plot.runs) layout.legend.push_back({run.label, {}, {}});
  const double top = layout.area.frame.max_px.y() + 3.6 * style.font_px + 10.0;
  const double bottom = layoutLegend(canvas, layout.legend, layout.area.frame.max_px.x(), top, data_w, style.font_px);
  layout.height = std::ceil(bottom + 14.0);
  return layout;
}

Image runsPlotImage(const RunsPlot& plot, const RunsStyle& style) {
  RunsLayout layout;
  withMeasuringCanvas(style.font_path, [&](Canvas& c) { layout = runsLayout(c, plot, style); });
  return rasterFigure(static_cast<int>(std::ceil(layout.width)), static_cast<int>(std::ceil(layout.height)),
                      [&](Canvas& c) { draw(c, plot, layout, style); }, style.font_path);
}

void writeRunsPlot(const RunsPlot& plot, const std::string& path, const RunsStyle& style) {
  RunsLayout layout;
  withMeasuringCanvas(style.font_path, [&](Canvas& c) { layout = runsLayout(c, plot, style); });
  writeFigure(path, layout.width, layout.height, [&](Canvas& c) { draw(c, plot, layout, style); }, style.font_path);
}

}  // namespace lookout::render
