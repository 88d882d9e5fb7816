#pragma once
// The renderer's part of `lookout run`: the frame and video observer when
// --video or --frames asked for one (none otherwise: OSMesa is not even
// loaded), and the recorder behind the run's figures (path, distance and
// speed, drawn with Cairo), written beside summary.json after the run.
//
//   RunRendering rendering(options.video, options.frames);
//   rendering.attach(episode);
//   const Summary summary = episode.run();      // the video is finished at its end
//   writeSummaryJson(summary, out / "summary.json");
//   rendering.writePlots(out.string());          // while `episode` still exists

#include <string>
#include <vector>

#include "lookout/render/plot_observer.hpp"
#include "lookout/render/render_observer.hpp"
#include "lookout/scenarios/episode.hpp"

namespace lookout::apps {

class RunRendering {
 public:
  // video: FILE.mp4, .webm or .gif, or empty; frames: DIR or empty;
  // formats: the figures' (--plot-formats).
  RunRendering(const std::string& video, const std::string& frames,
               std::vector<render::FigureFormat> formats = {render::FigureFormat::Png});

  // Adds the observers to the episode (they must outlive its run()).
  void attach(scenarios::Episode& episode);
  // The figures into out_dir; returns their paths.
  std::vector<std::string> writePlots(const std::string& out_dir) const;

  bool rendersFrames() const { return outputs_.any(); }

 private:
  render::RenderOutputs outputs_;
  render::RenderObserver frames_;
  render::PlotObserver plots_;
};

}  // namespace lookout::apps
