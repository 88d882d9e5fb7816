// `--set KEY=VALUE` on a valid scenario: each line of the input is one
// override, split at its first '=' as the command line does. Loads or
// throws InputError.
#include <vector>

#include "fuzz_input.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/input_error.hpp"

namespace {

// tests/scenarios/scenario_file_fixture.cpp's room.
const char* const kRoom = R"(name: room
map:
  resolution: 0.05
  walls:
    - box: {center: [2, -0.1], size: [4.4, 0.2]}
    - box: {center: [2, 3.1], size: [4.4, 0.2]}
    - box: {center: [-0.1, 1.5], size: [0.2, 3]}
    - box: {center: [4.1, 1.5], size: [0.2, 3]}
robot:
  start: [0.8, 1.5, 0]
  goal: [3.2, 1.5]
humans:
  - name: a
    start: [2.0, 0.6]
    route: [[2.0, 2.4]]
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string room = lookout::fuzz::writeInput(
      "room.yaml", reinterpret_cast<const std::uint8_t*>(kRoom), std::char_traits<char>::length(kRoom));
  std::vector<lookout::scenarios::Override> overrides;
  const std::string text(reinterpret_cast<const char*>(data), size);
  size_t start = 0;
  while (start <= text.size() && overrides.size() < 16) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const size_t equals = line.find('=');
    if (equals != std::string::npos && equals > 0) {
      overrides.push_back({line.substr(0, equals), line.substr(equals + 1), "--set", 0});
    }
    start = end + 1;
  }
  try {
    lookout::scenarios::loadScenario(room, overrides);
  } catch (const lookout::sim::InputError&) {
  }
  return 0;
}
