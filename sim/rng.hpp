#pragma once
// The episode's one random generator. xoshiro256** seeded through splitmix64,
// with its own uniform and normal draws, so that the same seed gives the same
// numbers on every standard library (std:: distributions are not portable).

#include <cstdint>

namespace lookout::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);

  std::uint64_t next();
  // Uniform in [0, 1).
  double uniform();
  double uniform(double low, double high);
  // Gaussian (Box-Muller, no cached second value so draws stay simple to replay).
  double normal(double mean, double stddev);
  // Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n);

 private:
  std::uint64_t s_[4];
};

}  // namespace lookout::sim
