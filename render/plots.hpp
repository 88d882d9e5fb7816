#pragma once
// Figures of a finished run, written beside summary.json in each format asked
// for (PNG by default; SVG and PDF from the same drawing, see canvas.hpp):
//   path.*      the map, the robot's path and each person's track coloured
//               by time (viridis, one colour bar for all), start markers,
//               the people named, the closest approach marked on both
//               tracks, a legend;
//   distance.*  centre distance and clearance (surface to surface) to each
//               person over time, over HuNavSim's proxemic zones (intimate
//               < 0.45 m, personal 0.45-1.2 m, social 1.2-3.6 m), the
//               closest approach marked;
//   speed.*     linear and angular speed over time, the planner's mode as a
//               coloured strip above them (a legend names the modes, so no
//               label can crowd another at a quick change).
// Drawn with Cairo, no GL. Each figure has a layout function (where things
// go, used by the drawing and by tests) and a draw function.

#include <string>
#include <vector>

#include "lookout/render/canvas.hpp"
#include "lookout/render/figure_file.hpp"
#include "lookout/render/map_figure.hpp"
#include "lookout/render/plot_axes.hpp"
#include "lookout/scenarios/episode_observer.hpp"
#include "lookout/scenarios/step_record.hpp"

namespace lookout::render {

struct PlotStyle {
  double path_width_px = 900;  // the path figure's height follows the map's aspect
  double distance_width_px = 1000;
  double distance_height_px = 520;
  double speed_width_px = 1000;
  double speed_height_px = 520;
  double font_px = 14;
  std::string font_path = kDefaultFontPath;
  MapFigureColors map;
  Color axes{0.1f, 0.1f, 0.1f, 1.0f};
  Color grid{0.88f, 0.88f, 0.90f, 1.0f};
  Color linear{0.12f, 0.35f, 0.80f, 1.0f};
  Color angular{0.90f, 0.45f, 0.10f, 1.0f};
  Color closest{0.85f, 0.05f, 0.45f, 1.0f};  // the closest-approach markers (magenta-red, apart from viridis)
  Color casing{0.1f, 0.1f, 0.1f, 1.0f};      // dark edge under the robot's path
  // Proxemic zones, shaded darker the closer (reads in grey print).
  Color intimate{0.96f, 0.70f, 0.70f, 1.0f};
  Color personal{0.99f, 0.84f, 0.76f, 1.0f};
  Color social{0.99f, 0.94f, 0.86f, 1.0f};
  double robot_path_px = 3.5;
  double human_track_px = 1.8;
};

// The closest recorded approach: the step and the person at the smallest
// centre distance over the run (every recorded step, every person; the
// first when several tie). person is -1 when there are no people.
struct ClosestApproach {
  int step = -1;
  int person = -1;
  double distance = 0.0;   // m, centre to centre
  double clearance = 0.0;  // m, surface to surface
  double time = 0.0;       // s
};
ClosestApproach closestApproach(const std::vector<scenarios::StepRecord>& steps, double robot_radius);

// A person's name: the scenario's, or "h<i>" as in log.csv's columns.
std::string personName(const scenarios::EpisodeInfo& info, std::size_t i);

// HuNavSim's proxemic zones, metres.
constexpr double kIntimateZone = 0.45, kPersonalZone = 1.2, kSocialZone = 3.6;

struct PathLayout {
  double width = 0, height = 0;
  MapArea area;
  Box colorbar;
  Ticks colorbar_ticks;
  double t0 = 0.0, t1 = 1.0;
  std::vector<LegendEntry> legend;
  std::vector<Box> names;   // one per person, at its track's start
  std::vector<Box> labels;  // every text placed on the map (names, the closest approach's note)
  ClosestApproach closest;
  Vec2 closest_robot_px = Vec2::Zero(), closest_person_px = Vec2::Zero();
};

struct DistanceLayout {
  double width = 0, height = 0;
  PlotFrame frame;
  Ticks x_ticks, y_ticks;
  std::vector<LegendEntry> legend;
  ClosestApproach closest;
  Vec2 closest_px = Vec2::Zero();  // the marker on the closest person's distance curve
};

struct SpeedLayout {
  double width = 0, height = 0;
  PlotFrame frame;
  Ticks x_ticks, y_ticks;
  Box mode_strip;
  std::vector<LegendEntry> legend;  // the two speeds, then the modes that occur
};

// Layouts measure text on `canvas`; draw functions draw a layout.
// Throw std::invalid_argument when steps is empty.
PathLayout pathLayout(Canvas& canvas, const std::vector<scenarios::StepRecord>& steps,
                      const scenarios::EpisodeInfo& info, const PlotStyle& style = PlotStyle{});
void drawPathPlot(Canvas& canvas, const PathLayout& layout, const std::vector<scenarios::StepRecord>& steps,
                  const scenarios::EpisodeInfo& info, const PlotStyle& style = PlotStyle{});
DistanceLayout distanceLayout(Canvas& canvas, const std::vector<scenarios::StepRecord>& steps,
                              const scenarios::EpisodeInfo& info, const PlotStyle& style = PlotStyle{});
void drawDistancePlot(Canvas& canvas, const DistanceLayout& layout, const std::vector<scenarios::StepRecord>& steps,
                      const scenarios::EpisodeInfo& info, const PlotStyle& style = PlotStyle{});
SpeedLayout speedLayout(Canvas& canvas, const std::vector<scenarios::StepRecord>& steps,
                        const scenarios::EpisodeInfo& info, const PlotStyle& style = PlotStyle{});
void drawSpeedPlot(Canvas& canvas, const SpeedLayout& layout, const std::vector<scenarios::StepRecord>& steps,
                   const scenarios::EpisodeInfo& info, const PlotStyle& style = PlotStyle{});

enum class RunFigure { Path, Distance, Speed };
const char* runFigureName(RunFigure figure);  // "path", "distance", "speed"

// One figure as an image (what its PNG holds), and its layout.
Image runFigureImage(RunFigure figure, const std::vector<scenarios::StepRecord>& steps,
                     const scenarios::EpisodeInfo& info, const PlotStyle& style = PlotStyle{});

// Writes path, distance and speed into dir (created as needed) in each
// format, and returns the files written. Throws sim::InputError when dir
// cannot be created or a file written, std::invalid_argument when steps is
// empty.
std::vector<std::string> writePlots(const std::vector<scenarios::StepRecord>& steps, const scenarios::EpisodeInfo& info,
                                    const std::string& dir,
                                    const std::vector<FigureFormat>& formats = {FigureFormat::Png},
                                    const PlotStyle& style = PlotStyle{});

}  // namespace lookout::render
