// Sample statistics of the sweep's tables, on samples worked by hand.

#include "lookout/experiments/stats.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace lookout::experiments {
namespace {

TEST(SampleStats, AWorkedSample) {
  // {2, 4, 4, 4, 5, 5, 7, 9}: sum 40, mean 5; squared deviations
  // 9 + 1 + 1 + 1 + 0 + 0 + 4 + 16 = 32, sample variance 32 / 7, sd 2.13809;
  // t(0.975, 7) = 2.365, half-width 2.365 * 2.13809 / sqrt(8) = 1.78778.
  const SampleStats s = sampleStats({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  ASSERT_TRUE(s.sd.has_value());
  EXPECT_NEAR(*s.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_NEAR(*s.ci95_low, 5.0 - 1.78778, 1e-5);
  EXPECT_NEAR(*s.ci95_high, 5.0 + 1.78778, 1e-5);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
}

TEST(SampleStats, OneValueHasNoSpreadAndNoneHasNothing) {
  const SampleStats one = sampleStats({1.25});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 1.25);
  EXPECT_FALSE(one.sd.has_value());
  EXPECT_FALSE(one.ci95_low.has_value());
  EXPECT_EQ(sampleStats({}).n, 0);
  // Equal values: sd 0, the interval collapses onto the mean.
  const SampleStats same = sampleStats({0.5, 0.5, 0.5});
  EXPECT_EQ(*same.sd, 0.0);
  EXPECT_EQ(*same.ci95_low, 0.5);
}

TEST(StudentT, TableAndSeriesAgree) {
  // Tabulated: t(0.975, 1) = 12.706, t(0.975, 19) = 2.093, t(0.975, 30) = 2.042;
  // the series past the table: 40 -> 2.021, 60 -> 2.000, 120 -> 1.980, large -> z = 1.960.
  EXPECT_DOUBLE_EQ(studentT975(1), 12.706);
  EXPECT_DOUBLE_EQ(studentT975(19), 2.093);
  EXPECT_DOUBLE_EQ(studentT975(30), 2.042);
  EXPECT_NEAR(studentT975(40), 2.021, 5e-4);
  EXPECT_NEAR(studentT975(60), 2.000, 5e-4);
  EXPECT_NEAR(studentT975(120), 1.980, 5e-4);
  EXPECT_NEAR(studentT975(1000000), 1.960, 5e-4);
}

}  // namespace
}  // namespace lookout::experiments
