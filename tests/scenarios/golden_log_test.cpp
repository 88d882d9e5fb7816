// Golden hashes: each built-in scenario's log.csv, run canonically (as
// written, without the variation drawn from the seed) with its own planner
// and seed, hashes to a recorded value. Any change of behaviour anywhere
// (physics, humans, perception, planning, the log format) changes the hash.
// When a change is intended, run the test, check the new behaviour, and
// record the hash it prints.

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>

#include "scenario_file_fixture.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/fnv1a.hpp"

namespace lookout::scenarios {
namespace {

std::string logOf(const std::string& name) {
  testing::TempDir dir;
  const std::string path = (dir.path() / "log.csv").string();
  EpisodeOptions options;
  options.canonical = true;
  Episode episode(loadScenario(std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/" + name + ".yaml"), options);
  CsvLog log(path);
  episode.addObserver(&log);
  episode.run();
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Golden {
  const char* scenario;
  std::uint64_t hash;
};

void PrintTo(const Golden& golden, std::ostream* out) { *out << golden.scenario; }

class GoldenLog : public ::testing::TestWithParam<Golden> {};

TEST_P(GoldenLog, MatchesRecordedHash) {
  const std::string log = logOf(GetParam().scenario);
  ASSERT_GT(log.size(), 0u);
  const std::uint64_t hash = sim::Fnv1a().add(log).value();
  EXPECT_EQ(hash, GetParam().hash) << "new hash: 0x" << std::hex << hash << "ull";
}

INSTANTIATE_TEST_SUITE_P(BuiltIn, GoldenLog,
                         ::testing::Values(Golden{"door", 0x991a4192a351a495ull},
                                           Golden{"corridor", 0x7d5fb5d6a906cd02ull},
                                           Golden{"office", 0xef5618b79dc56e7ull}),
                         [](const auto& info) { return std::string(info.param.scenario); });

}  // namespace
}  // namespace lookout::scenarios
