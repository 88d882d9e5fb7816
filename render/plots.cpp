// Writing both plots (see plots.hpp).

#include "render/plots.hpp"

#include <filesystem>
#include <system_error>

#include "render/png_io.hpp"
#include "sim/input_error.hpp"

namespace lookout::render {

PlotFiles writePlots(const std::vector<scenarios::StepRecord>& steps, const scenarios::EpisodeInfo& info,
                     const std::string& dir, const PlotStyle& style) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) throw sim::InputError(dir, 0, "--out", "the folder cannot be created");
  PlotFiles files{(fs::path(dir) / "path.png").string(), (fs::path(dir) / "speed.png").string()};
  writePng(files.path_png, pathPlot(steps, info, style), 6);
  writePng(files.speed_png, speedPlot(steps, info, style), 6);
  return files;
}

}  // namespace lookout::render
