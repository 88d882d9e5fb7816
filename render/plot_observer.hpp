#pragma once
// Records what the plots need from each step (time, pose, twist, mode,
// humans; no scans, no plans) so that the run's figures (plots.hpp) can be
// written after the run without keeping every full record.

#include <string>
#include <vector>

#include "lookout/render/plots.hpp"
#include "lookout/scenarios/episode_observer.hpp"

namespace lookout::render {

class PlotObserver : public scenarios::EpisodeObserver {
 public:
  explicit PlotObserver(std::vector<FigureFormat> formats = {FigureFormat::Png}, PlotStyle style = PlotStyle{})
      : formats_(std::move(formats)), style_(std::move(style)) {}

  void begin(const scenarios::EpisodeInfo& info) override;
  void step(const scenarios::StepRecord& record) override;

  // Writes path, distance and speed into dir in each format, and returns the
  // files. The episode that was observed must still exist (its map is
  // drawn). Throws std::logic_error before any step was recorded.
  std::vector<std::string> write(const std::string& dir) const;

  const std::vector<scenarios::StepRecord>& steps() const { return steps_; }

 private:
  std::vector<FigureFormat> formats_;
  PlotStyle style_;
  scenarios::EpisodeInfo info_;
  std::vector<scenarios::StepRecord> steps_;
};

}  // namespace lookout::render
