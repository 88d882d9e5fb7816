// A recorded track's CSV reader on arbitrary bytes: every track it returns
// has at least 2 rows, finite and strictly increasing in time, or it throws
// InputError. The first byte picks the id asked (none, "1" or "a").
#include <cmath>
#include <cstdlib>
#include <string>

#include "lookout/agents/track_file.hpp"
#include "lookout/sim/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const char* ids[] = {"", "1", "a"};
  const std::string id = ids[data[0] % 3];
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    const auto points = lookout::agents::parseTrack(text, "track.csv", id);
    if (points.size() < 2) std::abort();
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (!std::isfinite(points[k].time) || !points[k].position.allFinite()) std::abort();
      if (k > 0 && !(points[k].time > points[k - 1].time)) std::abort();
    }
  } catch (const lookout::sim::InputError&) {
  }
  return 0;
}
