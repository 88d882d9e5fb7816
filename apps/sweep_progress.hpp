#pragma once
// The sweep's progress: on a terminal, one line redrawn in place (a bar, the
// runs done of the total, the failures so far, an estimate of the time
// left); otherwise a plain line every few seconds, for logs.

#include <chrono>

#include "lookout/experiments/sweep_runner.hpp"

namespace lookout::apps {

class SweepProgressLine {
 public:
  explicit SweepProgressLine(bool enabled);
  ~SweepProgressLine();

  void update(const experiments::SweepProgress& progress);
  void finish();

 private:
  void print(const experiments::SweepProgress& progress, bool last);

  bool enabled_;
  bool terminal_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
  experiments::SweepProgress latest_;
};

}  // namespace lookout::apps
