// The map image decoder (PGM by hand, PNG by libpng) on arbitrary bytes:
// decodes or throws InputError.
#include "fuzz_input.hpp"
#include "lookout/sim/gray_image.hpp"
#include "lookout/sim/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lookout::fuzz::writeInput("image", data, size);
  try {
    lookout::sim::readGrayImage(path);
  } catch (const lookout::sim::InputError&) {
  }
  return 0;
}
