#pragma once
// The fixed-step clock: time is an integer count of physics steps, so that
// control ticks fall on exact steps and runs replay bit for bit.

#include <algorithm>
#include <cmath>

namespace lookout::sim {

class FixedClock {
 public:
  FixedClock(double time_step, double control_rate_hz)
      : time_step_(time_step),
        steps_per_control_(std::max(1L, std::lround(1.0 / (control_rate_hz * time_step)))) {}

  double timeStep() const { return time_step_; }
  long stepsPerControl() const { return steps_per_control_; }
  double controlPeriod() const { return steps_per_control_ * time_step_; }
  long long steps() const { return steps_; }
  double time() const { return steps_ * time_step_; }
  bool isControlStep() const { return steps_ % steps_per_control_ == 0; }
  void tick() { ++steps_; }

 private:
  double time_step_;
  long steps_per_control_;
  long long steps_ = 0;
};

}  // namespace lookout::sim
