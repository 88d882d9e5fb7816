// `lookout detect --poses FILE.csv`'s reader on arbitrary bytes: every pose
// it returns is finite with its yaw in (-pi, pi], or it throws InputError.
#include <cmath>
#include <cstdlib>

#include "fuzz_input.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/pose_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lookout::fuzz::writeInput("poses.csv", data, size);
  try {
    for (const auto& pose : lookout::sim::readPoseFile(path)) {
      const bool finite = std::isfinite(pose.x) && std::isfinite(pose.y);
      if (!finite || !(pose.yaw > -lookout::sim::kPi - 1e-12 && pose.yaw <= lookout::sim::kPi + 1e-12)) std::abort();
    }
  } catch (const lookout::sim::InputError&) {
  }
  return 0;
}
