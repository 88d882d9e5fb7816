#pragma once
// Several runs on one map (`lookout plot`): each run's robot path in its own
// colour (tab10, so that planners on the same scene tell apart), its start
// and the goal marked, and a legend naming each run ("cohan-invisible seed 3").

#include <string>
#include <vector>

#include "lookout/render/map_figure.hpp"
#include "lookout/render/plot_axes.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::render {

struct RunPath {
  std::string label;
  std::vector<Vec2> robot;  // positions, in order
  Vec2 goal = Vec2::Zero();
};

struct RunsPlot {
  std::string title;
  const sim::OccupancyGrid* grid = nullptr;  // may be null (walls only)
  std::vector<sim::Polygon> walls;
  std::vector<RunPath> runs;
};

struct RunsLayout {
  double width = 0, height = 0;
  MapArea area;
  std::vector<LegendEntry> legend;  // one per run, in order
};

struct RunsStyle {
  double width_px = 900;
  double font_px = 14;
  std::string font_path = kDefaultFontPath;
  MapFigureColors map;
  double path_px = 2.6;
};

RunsLayout runsLayout(Canvas& canvas, const RunsPlot& plot, const RunsStyle& style = RunsStyle{});
Image runsPlotImage(const RunsPlot& plot, const RunsStyle& style = RunsStyle{});
// PNG, SVG or PDF by the name's extension (figure_file.hpp).
void writeRunsPlot(const RunsPlot& plot, const std::string& path, const RunsStyle& style = RunsStyle{});

}  // namespace lookout::render
