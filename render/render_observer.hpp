#pragma once
// The renderer as an episode observer (apps/ attaches it for --video and
// --frames). Frames follow SIMULATED time at the scenario's frame rate: the
// episode records at the control rate, and frame k shows the latest record
// at or before time k / fps (from the first record). At 10 fps on 10 Hz
// records every record is a frame; at 5 fps every other; at 30 fps each
// record is repeated three times; so the video lasts as long as the run.
// A record is drawn at most once, however many frames repeat it, and none
// is drawn that no frame shows.
//
// An observer with no output does nothing at all: it never creates a GL
// context, so asking for no video costs a run nothing.

#include <memory>
#include <string>
#include <vector>

#include "lookout/render/gl_context.hpp"
#include "lookout/render/scene_style.hpp"
#include "lookout/render/video_encoder.hpp"
#include "lookout/scenarios/episode_observer.hpp"

namespace lookout::render {

class FrameWriter;
class SceneRenderer;

struct RenderOutputs {
  std::string frames_dir;  // --frames DIR: PNG frames; empty for none
  std::string video_path;  // --video FILE.mp4; empty for none
  SceneStyle style;
  Antialiasing antialiasing = Antialiasing::Auto;
  VideoConfig video;

  bool any() const { return !frames_dir.empty() || !video_path.empty(); }
};

class RenderObserver : public scenarios::EpisodeObserver {
 public:
  explicit RenderObserver(RenderOutputs outputs);
  ~RenderObserver() override;

  // Throws sim::InputError on bad render settings (fps, size, camera),
  // std::runtime_error when OSMesa, the font or ffmpeg fail.
  void begin(const scenarios::EpisodeInfo& info) override;
  void step(const scenarios::StepRecord& record) override;
  // Finishes the video (it appears under its name only now).
  void end(const scenarios::EpisodeEnd& end) override;

  int framesEmitted() const { return frames_; }     // frames written (each to every output)
  int recordsDrawn() const { return drawn_; }       // records actually rendered
  bool hasContext() const { return renderer_ != nullptr; }

 private:
  void emit(const Image& frame, const scenarios::StepRecord& record);

  RenderOutputs outputs_;
  double fps_ = 10.0;
  double period_ = 0.1;
  bool started_ = false;
  double t0_ = 0.0;
  int frames_ = 0;
  int drawn_ = 0;
  std::vector<sim::Vec2> trail_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<FrameWriter> frames_out_;
  std::unique_ptr<VideoEncoder> video_;
};

// How many frames at `fps` start before simulated time `t` (measured from the
// first record): frame k starts at k / fps. Rounding-safe: a frame that starts
// exactly at t (within 1e-6 of a frame) is not counted.
int framesBefore(double t, double fps);

}  // namespace lookout::render
