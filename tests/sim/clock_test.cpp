// The fixed-step clock: control ticks on exact physics steps.

#include "lookout/sim/clock.hpp"

#include <gtest/gtest.h>

namespace lookout::sim {
namespace {

// 100 Hz physics, 10 Hz control: every 10th step is a control step, period 0.1 s.
// 100 Hz physics, 8 Hz control: 1 / (8 * 0.01) = 12.5 rounds to 13 steps, 0.13 s.
TEST(FixedClockTest, ControlStepsFallOnWholeSteps) {
  FixedClock clock(0.01, 10.0);
  EXPECT_EQ(clock.stepsPerControl(), 10);
  EXPECT_DOUBLE_EQ(clock.controlPeriod(), 0.1);
  int control = 0;
  for (int i = 0; i < 100; ++i) {
    if (clock.isControlStep()) ++control;
    clock.tick();
  }
  EXPECT_EQ(control, 10);
  EXPECT_EQ(clock.steps(), 100);
  EXPECT_DOUBLE_EQ(clock.time(), 1.0);
  EXPECT_EQ(FixedClock(0.01, 8.0).stepsPerControl(), 13);
  EXPECT_EQ(FixedClock(0.01, 1000.0).stepsPerControl(), 1);  // never below one step
}

}  // namespace
}  // namespace lookout::sim
