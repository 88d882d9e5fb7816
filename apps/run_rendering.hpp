#pragma once
// The renderer's part of `lookout run`: the frame and video observer when
// --video or --frames asked for one (none otherwise: no GL context is made),
// and the recorder behind path.png and speed.png, written beside
// summary.json after the run.
//
//   RunRendering rendering(options.video, options.frames);
//   rendering.attach(episode);
//   const Summary summary = episode.run();      // the video is finished at its end
//   writeSummaryJson(summary, out / "summary.json");
//   rendering.writePlots(out.string());          // while `episode` still exists

#include <string>

#include "render/plot_observer.hpp"
#include "render/render_observer.hpp"
#include "scenarios/episode.hpp"

namespace lookout::apps {

class RunRendering {
 public:
  // video: FILE.mp4 or empty; frames: DIR or empty.
  RunRendering(const std::string& video, const std::string& frames);

  // Adds the observers to the episode (they must outlive its run()).
  void attach(scenarios::Episode& episode);
  // path.png and speed.png into out_dir.
  render::PlotFiles writePlots(const std::string& out_dir) const;

  bool rendersFrames() const { return outputs_.any(); }

 private:
  render::RenderOutputs outputs_;
  render::RenderObserver frames_;
  render::PlotObserver plots_;
};

}  // namespace lookout::apps
