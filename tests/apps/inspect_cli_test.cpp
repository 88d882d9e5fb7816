// `lookout inspect`: a run's steps as the planner saw them, from the command line.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cli_fixture.hpp"
#include "fixtures/temp_dir.hpp"

namespace {

using lookout::testing::lookout;
using lookout::testing::Result;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(InspectCli, PrintsTheStepsOfTheWindowAsTheRunHadThem) {
  // door.yaml at 10 Hz: the window 1.0-1.2 s holds the steps at 1.0, 1.1 and
  // 1.2. cohan optimizes a band, so each step has costs.
  const Result r = lookout("inspect scenarios/library/door.yaml --planner cohan --seed 3 --from 1.0 --to 1.2 2>&1");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(count(r.output, "\nt ") + (r.output.rfind("t ", 0) == 0 ? 1 : 0), 3) << r.output;
  EXPECT_EQ(r.output.rfind("t 1.00  robot (", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("\nt 1.20  robot ("), std::string::npos) << r.output;
  EXPECT_EQ(count(r.output, "  costs: time "), 3) << r.output;

  // The same run as `lookout run`: the robot's x at 1.1 s is log.csv's.
  lookout::testing::TempDir dir;
  ASSERT_EQ(lookout("run scenarios/library/door.yaml --planner cohan --seed 3 --quiet --out " + dir.path().string() + "/run")
                .code,
            0);
  std::ifstream log(dir.path() / "run" / "log.csv");
  std::string line, at_1_1;
  while (std::getline(log, line)) {
    if (line.rfind("1.100,", 0) == 0) at_1_1 = line;
  }
  ASSERT_FALSE(at_1_1.empty());
  std::stringstream fields(at_1_1);
  std::string time, x, y;
  std::getline(fields, time, ',');
  std::getline(fields, x, ',');
  const Result csv = lookout("inspect scenarios/library/door.yaml --planner cohan --seed 3 --from 1.1 --to 1.1 --csv");
  ASSERT_EQ(csv.code, 0) << csv.output;
  EXPECT_EQ(csv.output.rfind("time,x,y,yaw,v,w,cmd_v,cmd_w,mode,planner_ok,plan_poses,plan_duration,cost_time,", 0),
            0u)
      << csv.output;
  const std::string row = csv.output.substr(csv.output.find('\n') + 1);
  EXPECT_EQ(row.substr(0, row.find(",", row.find(",") + 1)), "1.100," + x) << row;
}

TEST(InspectCli, AWindowEndingBeforeItStartsIsBadInput) {
  const Result r = lookout("inspect scenarios/library/door.yaml --from 3 --to 2 2>&1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--to"), std::string::npos) << r.output;
  EXPECT_EQ(lookout("inspect scenarios/library/door.yaml --from -1 2>&1").code, 2);
  EXPECT_EQ(lookout("inspect no/such/file.yaml 2>&1").code, 2);
}

}  // namespace
