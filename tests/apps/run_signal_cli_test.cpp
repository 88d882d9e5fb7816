// `lookout run` stopped by SIGTERM or Ctrl-C (SIGINT): it ends at its next
// control step, removes what it had begun to write (log.csv.part, a new
// --out folder) and exits 128 + the signal.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_fixture.hpp"
#include "fixtures/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;

using lookout::testing::lookoutBinary;
using lookout::testing::Result;
using lookout::testing::shell;

// A run that cannot end for minutes: the robot crawls at 1 cm/s with 3000 s
// of simulated time allowed. `timeout` sends the signal after 1.5 s.
Result stoppedRun(const std::string& signal, const fs::path& out) {
  return shell("timeout --preserve-status -s " + signal + " 1.5 " + lookoutBinary() +
               " run scenarios/library/corridor.yaml --quiet --set robot.limits.max_forward=0.01"
               " --set simulation.time_limit=3000 --out " + out.string());
}

TEST(RunSignals, SigtermLeavesNoPartialLogAndExits143) {
  lookout::testing::TempDir dir;
  const fs::path existing = dir.path() / "existing";
  fs::create_directories(existing);
  std::ofstream(existing / "notes.txt") << "mine\n";
  const Result r = stoppedRun("TERM", existing);
  EXPECT_EQ(r.code, 143) << r.output;
  EXPECT_NE(r.output.find("interrupted:"), std::string::npos) << r.output;
  // Only the file that was there before.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(existing)) {
    EXPECT_EQ(entry.path().filename(), "notes.txt");
    ++files;
  }
  EXPECT_EQ(files, 1);
}

TEST(RunSignals, CtrlCRemovesTheOutFolderItMadeAndExits130) {
  lookout::testing::TempDir dir;
  const fs::path fresh = dir.path() / "fresh";
  const Result r = stoppedRun("INT", fresh);
  EXPECT_EQ(r.code, 130) << r.output;
  EXPECT_FALSE(fs::exists(fresh));
}

}  // namespace
