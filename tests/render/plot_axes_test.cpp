// Ticks and labels of plot axes, by hand.

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/render/plot_axes.hpp"

namespace lookout::render {
namespace {

TEST(PlotAxesTest, NiceTicksUseOneTwoOrFiveTimesAPowerOfTen) {
  // 0..10 in about 5: raw step 2 -> 2; ticks 0, 2, ..., 10.
  const Ticks a = niceTicks(0.0, 10.0, 5);
  EXPECT_DOUBLE_EQ(a.step, 2.0);
  EXPECT_EQ(a.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  // 0..19.9 in about 8: raw 2.49 -> 5; ticks 0, 5, 10, 15.
  const Ticks b = niceTicks(0.0, 19.9, 8);
  EXPECT_DOUBLE_EQ(b.step, 5.0);
  EXPECT_EQ(b.values, (std::vector<double>{0, 5, 10, 15}));
  // -0.33..0.72 in about 6: raw 0.175 -> 0.2; ticks -0.2 .. 0.6.
  const Ticks c = niceTicks(-0.33, 0.72, 6);
  EXPECT_NEAR(c.step, 0.2, 1e-12);
  ASSERT_EQ(c.values.size(), 5u);
  EXPECT_NEAR(c.values.front(), -0.2, 1e-12);
  EXPECT_DOUBLE_EQ(c.values[1], 0.0);  // exactly zero, not -1e-17
  EXPECT_NEAR(c.values.back(), 0.6, 1e-12);
}

TEST(PlotAxesTest, DegenerateRangesGiveOneTickOrNone) {
  EXPECT_EQ(niceTicks(3.0, 3.0).values, (std::vector<double>{3.0}));
  EXPECT_TRUE(niceTicks(0.0, std::nan("")).values.empty());
}

TEST(PlotAxesTest, LabelsHaveTheDecimalsTheStepNeeds) {
  EXPECT_EQ(tickLabel(10.0, 5.0), "10");
  EXPECT_EQ(tickLabel(0.4, 0.2), "0.4");
  EXPECT_EQ(tickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(tickLabel(-1e-17, 0.2), "0.0");
}

TEST(PlotAxesTest, FrameMapsDataToPixelsWithYUp) {
  PlotFrame f;
  f.min_px = {100, 50};
  f.max_px = {500, 250};
  f.x_lo = 0;
  f.x_hi = 4;
  f.y_lo = -1;
  f.y_hi = 1;
  // x = 1 is a quarter across: 100 + 0.25 * 400 = 200; y = 0 half way: 150.
  EXPECT_DOUBLE_EQ(f.toPixel(1.0, 0.0).x(), 200.0);
  EXPECT_DOUBLE_EQ(f.toPixel(1.0, 0.0).y(), 150.0);
  EXPECT_DOUBLE_EQ(f.toPixel(0.0, 1.0).y(), 50.0);  // top
}

}  // namespace
}  // namespace lookout::render
