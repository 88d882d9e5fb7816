#pragma once
// Plots of a finished run, written as PNG beside summary.json:
//   path.png   the robot's path over the map, coloured by time (blue at the
//              start to red at the end, as in the paper's Figs. 5, 7, 9),
//              with a colour bar and axes in metres;
//   speed.png  linear and angular speed over time, with the planner's mode
//              changes marked by vertical lines and labels.
// Drawn with the same OSMesa machinery as the frames (each plot in its own
// small context), text with FreeType.

#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/scene_style.hpp"
#include "render/text.hpp"
#include "scenarios/episode_observer.hpp"
#include "scenarios/step_record.hpp"

namespace lookout::render {

struct PlotStyle {
  int path_width_px = 900;    // the path plot's height follows the map's aspect
  int speed_width_px = 1000;
  int speed_height_px = 500;
  int font_px = 15;
  std::string font_path = kDefaultFontPath;
  int samples = 4;  // antialiasing samples per pixel
  MapColors map;
  Color wall{0.22f, 0.22f, 0.26f, 1.0f};
  Color axes{0.1f, 0.1f, 0.1f, 1.0f};
  Color grid{0.85f, 0.85f, 0.87f, 1.0f};
  Color linear{0.12f, 0.35f, 0.80f, 1.0f};
  Color angular{0.90f, 0.45f, 0.10f, 1.0f};
  Color mode_line{0.45f, 0.45f, 0.45f, 1.0f};
  Color human_path{0.55f, 0.55f, 0.55f, 0.8f};
  double footprint_every_s = 2.0;  // robot footprint outlines along the path; 0 for none
};

struct PlotFiles {
  std::string path_png;
  std::string speed_png;
};

// Writes path.png and speed.png into dir (created as needed) and returns
// their paths. info.grid may be null (walls only). Throws sim::InputError
// when dir cannot be created, std::invalid_argument when steps is empty.
PlotFiles writePlots(const std::vector<scenarios::StepRecord>& steps, const scenarios::EpisodeInfo& info,
                     const std::string& dir, const PlotStyle& style = PlotStyle{});

// The two plots as images (what writePlots saves).
Image pathPlot(const std::vector<scenarios::StepRecord>& steps, const scenarios::EpisodeInfo& info,
               const PlotStyle& style = PlotStyle{});
Image speedPlot(const std::vector<scenarios::StepRecord>& steps, const scenarios::EpisodeInfo& info,
                const PlotStyle& style = PlotStyle{});

}  // namespace lookout::render
