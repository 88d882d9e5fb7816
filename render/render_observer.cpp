// Frame scheduling in simulated time (see render_observer.hpp).

#include "lookout/render/render_observer.hpp"

#include <cmath>

#include "lookout/render/frame_writer.hpp"
#include "lookout/render/scene_renderer.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::render {

int framesBefore(double t, double fps) {
  if (!(t > 0.0)) return 0;
  return static_cast<int>(std::ceil(t * fps - 1e-6));
}

RenderObserver::RenderObserver(RenderOutputs outputs) : outputs_(std::move(outputs)) {}

RenderObserver::~RenderObserver() = default;

void RenderObserver::begin(const scenarios::EpisodeInfo& info) {
  started_ = false;
  frames_ = drawn_ = 0;
  trail_.clear();
  if (!outputs_.any()) return;
  fps_ = info.render.fps;
  period_ = info.control_period;
  // The render block's rules are checked by the SceneRenderer built below.
  LOOKOUT_CHECK(period_ > 0.0 && std::isfinite(period_), "the control period must be positive to render frames");
  renderer_ = std::make_unique<SceneRenderer>(info, outputs_.style, outputs_.antialiasing);
  if (!outputs_.frames_dir.empty()) frames_out_ = std::make_unique<FrameWriter>(outputs_.frames_dir);
  if (!outputs_.video_path.empty()) {
    video_ = std::make_unique<VideoEncoder>(outputs_.video_path, renderer_->layout().width,
                                            renderer_->layout().height, fps_, outputs_.video);
  }
}

void RenderObserver::step(const scenarios::StepRecord& record) {
  if (!renderer_) return;
  if (!started_) {
    t0_ = record.time;
    started_ = true;
  }
  trail_.push_back(record.robot.position());
  // This record is shown until the next one, a control period later.
  const int until = framesBefore(record.time - t0_ + period_, fps_);
  if (frames_ >= until) return;
  const Image& frame = renderer_->render(record, trail_);
  ++drawn_;
  while (frames_ < until) emit(frame, record);
}

void RenderObserver::emit(const Image& frame, const scenarios::StepRecord& record) {
  // Frame k shows simulated time t0 + k / fps (the record drawn is the latest at or before it).
  if (frames_out_) frames_out_->write(frame, t0_ + frames_ / fps_, record.index);
  if (video_) video_->write(frame);
  ++frames_;
}

void RenderObserver::end(const scenarios::EpisodeEnd& end) {
  (void)end;
  if (video_) {
    video_->finish();
    video_.reset();
  }
  frames_out_.reset();
  renderer_.reset();
}

}  // namespace lookout::render
