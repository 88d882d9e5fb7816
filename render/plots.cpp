// The closest approach, and writing a run's figures (see plots.hpp).

#include "lookout/render/plots.hpp"

#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "lookout/sim/input_error.hpp"

namespace lookout::render {

ClosestApproach closestApproach(const std::vector<scenarios::StepRecord>& steps, double robot_radius) {
  ClosestApproach best;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const auto& s = steps[i];
    for (std::size_t h = 0; h < s.humans.size(); ++h) {
      const double d = (s.humans[h].position - s.robot.position()).norm();
      if (best.person >= 0 && !(d < best.distance)) continue;
      best = {static_cast<int>(i), static_cast<int>(h), d, d - robot_radius - s.humans[h].radius, s.time};
    }
  }
  return best;
}

std::string personName(const scenarios::EpisodeInfo& info, std::size_t i) {
  if (i < info.human_names.size() && !info.human_names[i].empty()) return info.human_names[i];
  return "h" + std::to_string(i);
}

const char* runFigureName(RunFigure figure) {
  switch (figure) {
    case RunFigure::Path: return "path";
    case RunFigure::Distance: return "distance";
    case RunFigure::Speed: return "speed";
  }
  return "?";
}

namespace {

// The figure's size and a function that draws it, its layout found first.
struct PreparedFigure {
  double width = 0, height = 0;
  DrawFigure draw;
};

PreparedFigure prepare(RunFigure figure, const std::vector<scenarios::StepRecord>& steps,
                       const scenarios::EpisodeInfo& info, const PlotStyle& style) {
  if (steps.empty()) throw std::invalid_argument(std::string(runFigureName(figure)) + " figure: no recorded steps");
  PreparedFigure prepared;
  switch (figure) {
    case RunFigure::Path: {
      PathLayout layout;
      withMeasuringCanvas(style.font_path, [&](Canvas& c) { layout = pathLayout(c, steps, info, style); });
      prepared = {layout.width, layout.height,
                  [layout, &steps, &info, &style](Canvas& c) { drawPathPlot(c, layout, steps, info, style); }};
      break;
    }
    case RunFigure::Distance: {
      DistanceLayout layout;
      withMeasuringCanvas(style.font_path, [&](Canvas& c) { layout = distanceLayout(c, steps, info, style); });
      prepared = {layout.width, layout.height,
                  [layout, &steps, &info, &style](Canvas& c) { drawDistancePlot(c, layout, steps, info, style); }};
      break;
    }
    case RunFigure::Speed: {
      SpeedLayout layout;
      withMeasuringCanvas(style.font_path, [&](Canvas& c) { layout = speedLayout(c, steps, info, style); });
      prepared = {layout.width, layout.height,
                  [layout, &steps, &info, &style](Canvas& c) { drawSpeedPlot(c, layout, steps, info, style); }};
      break;
    }
  }
  return prepared;
}

}  // namespace

Image runFigureImage(RunFigure figure, const std::vector<scenarios::StepRecord>& steps,
                     const scenarios::EpisodeInfo& info, const PlotStyle& style) {
  const PreparedFigure f = prepare(figure, steps, info, style);
  return rasterFigure(static_cast<int>(std::ceil(f.width)), static_cast<int>(std::ceil(f.height)), f.draw,
                      style.font_path);
}

std::vector<std::string> writePlots(const std::vector<scenarios::StepRecord>& steps, const scenarios::EpisodeInfo& info,
                                    const std::string& dir, const std::vector<FigureFormat>& formats,
                                    const PlotStyle& style) {
  namespace fs = std::filesystem;
  if (steps.empty()) throw std::invalid_argument("writePlots: no recorded steps");
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw sim::InputError(dir, 0, "--out", "the folder cannot be created");
  std::vector<std::string> written;
  for (RunFigure figure : {RunFigure::Path, RunFigure::Distance, RunFigure::Speed}) {
    const PreparedFigure f = prepare(figure, steps, info, style);
    for (FigureFormat format : formats) {
      const std::string path = (fs::path(dir) / (std::string(runFigureName(figure)) + figureExtension(format))).string();
      writeFigure(path, f.width, f.height, f.draw, style.font_path);
      written.push_back(path);
    }
  }
  return written;
}

}  // namespace lookout::render
