// The numbers of a box plot (see distribution_plot.hpp). Quartiles follow
// numpy's default ("linear", Hyndman and Fan's type 7): the p-quantile of n
// sorted values sits at position h = (n - 1) p, between x[floor(h)] and the
// next value, so that readers can check a box against numpy.percentile.

#include <algorithm>
#include <cmath>

#include "lookout/render/distribution_plot.hpp"

namespace lookout::render {

namespace {

// sorted is not empty.
double quantile(const std::vector<double>& sorted, double p) {
  const double h = (sorted.size() - 1) * p;
  const std::size_t below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= sorted.size()) return sorted.back();
  return sorted[below] + (h - below) * (sorted[below + 1] - sorted[below]);
}

}  // namespace

BoxStats boxStats(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
               values.end());
  BoxStats stats;
  if (values.empty()) return stats;
  std::sort(values.begin(), values.end());
  stats.n = static_cast<int>(values.size());
  stats.min = values.front();
  stats.max = values.back();
  stats.q1 = quantile(values, 0.25);
  stats.median = quantile(values, 0.5);
  stats.q3 = quantile(values, 0.75);

  // Tukey's fences, 1.5 IQR beyond the box; the whiskers end at the last
  // values inside them (the quartiles themselves lie inside, so both exist).
  const double reach = 1.5 * (stats.q3 - stats.q1);
  const double low_fence = stats.q1 - reach, high_fence = stats.q3 + reach;
  stats.whisker_low = stats.max;
  stats.whisker_high = stats.min;
  for (double v : values) {
    if (v < low_fence || v > high_fence) {
      stats.outliers.push_back(v);
      continue;
    }
    stats.whisker_low = std::min(stats.whisker_low, v);
    stats.whisker_high = std::max(stats.whisker_high, v);
  }
  return stats;
}

}  // namespace lookout::render
