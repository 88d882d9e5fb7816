#pragma once
// Summary statistics of a sample, for the sweep's tables: mean, sample
// standard deviation, Student's t 95 % confidence interval of the mean, min
// and max.

#include <optional>
#include <vector>

namespace lookout::experiments {

struct SampleStats {
  int n = 0;
  double mean = 0.0;
  std::optional<double> sd;                // sample (n - 1) standard deviation; none for n < 2
  std::optional<double> ci95_low, ci95_high;  // mean -+ t(0.975, n - 1) sd / sqrt(n); none for n < 2
  double min = 0.0;
  double max = 0.0;
};

// The statistics of the values in the order given (the order fixes the
// rounding, so that the same values give the same bits). n = 0 for none.
SampleStats sampleStats(const std::vector<double>& values);

// The 0.975 quantile of Student's t distribution with `df` degrees of
// freedom (df >= 1): tabulated to df = 30, then the Cornish-Fisher series.
double studentT975(int df);

}  // namespace lookout::experiments
