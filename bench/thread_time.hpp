#pragma once
// This thread's CPU time, for benchmarks that count only their own work on a
// shared machine (pin with taskset).

#include <time.h>

namespace lookout::bench {

inline double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

}  // namespace lookout::bench
