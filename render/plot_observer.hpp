#pragma once
// Records what the plots need from each step (time, pose, twist, mode,
// humans; no scans, no plans) so that path.png and speed.png can be written
// after the run without keeping every full record.

#include <string>
#include <vector>

#include "render/plots.hpp"
#include "scenarios/episode_observer.hpp"

namespace lookout::render {

class PlotObserver : public scenarios::EpisodeObserver {
 public:
  explicit PlotObserver(PlotStyle style = PlotStyle{}) : style_(std::move(style)) {}

  void begin(const scenarios::EpisodeInfo& info) override;
  void step(const scenarios::StepRecord& record) override;

  // Writes path.png and speed.png into dir. The episode that was observed
  // must still exist (its map is drawn). Throws std::logic_error before any
  // step was recorded.
  PlotFiles write(const std::string& dir) const;

  const std::vector<scenarios::StepRecord>& steps() const { return steps_; }

 private:
  PlotStyle style_;
  scenarios::EpisodeInfo info_;
  std::vector<scenarios::StepRecord> steps_;
};

}  // namespace lookout::render
