// The episode generator: reproducible, matches the reference algorithm, and
// its draws have the right moments.

#include "lookout/sim/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace lookout::sim {
namespace {

// Seed 0: splitmix64 gives the state words e220a8397b1dcdaf, 6e789e6aa1b965f4,
// 06c45d188009454f, f88bb8a8724c81ec (the published splitmix64(0) sequence);
// xoshiro256**'s first output is rotl(s1 * 5, 7) * 9 = 99ec5f36cb75f2b4,
// then bf6e1f784956452a, 1a5f849d4933e6e0 (worked with a separate script).
TEST(RngTest, MatchesTheReferenceAlgorithm) {
  Rng rng(0);
  EXPECT_EQ(rng.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(rng.next(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(rng.next(), 0x1a5f849d4933e6e0ULL);
}

TEST(RngTest, SameSeedSameSequenceDifferentSeedDifferent) {
  Rng a(42), b(42), c(43);
  int differ = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differ += x != c.next();
  }
  EXPECT_EQ(differ, 1000);
  Rng d(7), e(7);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(d.uniform(), e.uniform());
    EXPECT_EQ(d.normal(1.0, 2.0), e.normal(1.0, 2.0));
  }
}

// 100000 uniforms: mean 0.5, standard error sqrt(1/12) / 316 = 0.0009, so
// 0.005 is over 5 standard errors. Variance 1/12 = 0.08333.
TEST(RngTest, UniformMoments) {
  Rng rng(1);
  const int n = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - mean * mean, 1.0 / 12.0, 0.002);
  for (int i = 0; i < 1000; ++i) {
    const double v = rng.uniform(-2.0, 3.0);
    ASSERT_GE(v, -2.0);
    ASSERT_LT(v, 3.0);
  }
}

// normal(2, 3) over 100000 draws: standard error of the mean 3 / 316 = 0.0095
// (tolerance 0.05), of the standard deviation about 3 / sqrt(2 n) = 0.0067.
TEST(RngTest, NormalMoments) {
  Rng rng(2);
  const int n = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal(2.0, 3.0);
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 2.0, 0.05);
  EXPECT_NEAR(std::sqrt(sum2 / n - mean * mean), 3.0, 0.04);
}

// below(6) over 60000 draws: each value 1/6 of the time, standard error
// sqrt(p (1 - p) / n) = 0.0015, tolerance 0.008.
TEST(RngTest, BelowIsUniformOverItsRange) {
  Rng rng(3);
  std::vector<int> counts(6, 0);
  const int n = 60000;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t k = rng.below(6);
    ASSERT_LT(k, 6u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(double(c) / n, 1.0 / 6.0, 0.008);
  EXPECT_EQ(rng.below(1), 0u);
  EXPECT_EQ(rng.below(0), 0u);
  // A range just over 2^63 rejects almost half the raw draws and must still
  // stay in range.
  const std::uint64_t big = (1ULL << 63) + 1;
  for (int i = 0; i < 100; ++i) EXPECT_LT(rng.below(big), big);
}

}  // namespace
}  // namespace lookout::sim
