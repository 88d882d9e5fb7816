// The scenario loader on arbitrary bytes: loads or throws InputError.
#include "fuzz_input.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = lookout::fuzz::writeInput("scenario.yaml", data, size);
  try {
    lookout::scenarios::loadScenario(path);
  } catch (const lookout::sim::InputError&) {
  }
  return 0;
}
