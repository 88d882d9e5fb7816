// Glue between `lookout run` and the renderer (see run_rendering.hpp).

#include "lookout/apps/run_rendering.hpp"

namespace lookout::apps {

namespace {

render::RenderOutputs outputsFor(const std::string& video, const std::string& frames) {
  render::RenderOutputs outputs;
  outputs.video_path = video;
  outputs.frames_dir = frames;
  return outputs;
}

}  // namespace

RunRendering::RunRendering(const std::string& video, const std::string& frames,
                           std::vector<render::FigureFormat> formats)
    : outputs_(outputsFor(video, frames)), frames_(outputs_), plots_(std::move(formats)) {}

void RunRendering::attach(scenarios::Episode& episode) {
  if (outputs_.any()) episode.addObserver(&frames_);
  episode.addObserver(&plots_);
}

std::vector<std::string> RunRendering::writePlots(const std::string& out_dir) const { return plots_.write(out_dir); }

}  // namespace lookout::apps
