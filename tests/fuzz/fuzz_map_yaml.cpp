// The ROS map loader's YAML on arbitrary bytes, beside a valid 4 x 3 image
// (free.pgm) that the YAML may name: loads or throws InputError.
#include "fuzz_input.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/ros_map.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string image = [] {
    const std::string pgm = std::string("P5\n4 3\n255\n") + std::string(12, '\xfe');
    return lookout::fuzz::writeInput("free.pgm", reinterpret_cast<const std::uint8_t*>(pgm.data()), pgm.size());
  }();
  // "image: free.pgm" in the fuzzed YAML resolves against its folder; the
  // image's own name carries this process's id, so the seeds name it as FREE.
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::string own = image.substr(image.rfind('/') + 1);
  for (size_t at = text.find("FREE"); at != std::string::npos; at = text.find("FREE", at + own.size())) {
    text.replace(at, 4, own);
  }
  const std::string path =
      lookout::fuzz::writeInput("map.yaml", reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  try {
    lookout::sim::loadRosMap(path);
  } catch (const lookout::sim::InputError&) {
  }
  return 0;
}
