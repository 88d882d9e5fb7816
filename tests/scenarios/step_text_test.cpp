// A step as text and as a CSV row, on a record built by hand.

#include "lookout/scenarios/step_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace lookout::scenarios {
namespace {

StepRecord handMade() {
  StepRecord r;
  r.time = 12.5;
  r.robot = sim::Pose2{8.25, 1.5, 0.5};
  r.twist = sim::Twist{0.2, -0.125};
  r.command = sim::Twist{0.25, 0.0};
  r.mode = planner::PlannerMode::PassThrough;
  r.plan = {{sim::Pose2{8.25, 1.5, 0.5}, 0.0}, {sim::Pose2{8.5, 1.75, 0.75}, 1.25}};
  r.plan_costs = {{"time", 1.25}, {"human_safety", 40.5}};
  perception::TrackedHuman seen;
  seen.id = 0;
  seen.position = sim::Vec2(8.75, 2.25);
  seen.velocity = sim::Vec2(0.0, -0.5);
  seen.visible = true;
  r.perception.humans.push_back(seen);
  HumanRecord truth;
  truth.position = sim::Vec2(8.75, 2.375);
  truth.velocity = sim::Vec2(0.0, -0.25);
  truth.active = true;
  truth.visible = true;
  r.humans.push_back(truth);
  return r;
}

TEST(StepText, SaysWhatThePlannerDidAndSaw) {
  // The sum of the costs is 1.25 + 40.5 = 41.75; the plan's 2 poses end at
  // (8.5, 1.75) after 1.25 s.
  const std::string text = stepText(handMade());
  EXPECT_EQ(text,
            "t 12.50  robot (8.250, 1.500, 0.500)  twist (0.200, -0.125)  command (0.250, 0.000)  pass_through\n"
            "  plan: 2 poses, 1.25 s, ends at (8.500, 1.750)\n"
            "  costs: time 1.25, human_safety 40.50; sum 41.75\n"
            "  tracked #0 at (8.750, 2.250) moving (0.000, -0.500), seen\n"
            "  human #0 at (8.750, 2.375) moving (0.000, -0.250), in view\n");
  // With the band, a line per pose; a failed plan says so.
  StepRecord failed = handMade();
  failed.planner_ok = false;
  const std::string band = stepText(failed, {true});
  EXPECT_NE(band.find("pass_through  FAILED (fallback command)\n"), std::string::npos) << band;
  EXPECT_NE(band.find("\n      1.25  (8.500, 1.750, 0.750)\n"), std::string::npos) << band;
}

TEST(StepText, CsvHasAColumnPerCostTermAndLeavesMissingOnesEmpty) {
  const std::vector<std::string> terms{"time", "obstacle", "human_safety"};
  EXPECT_EQ(stepCsvHeader(terms),
            "time,x,y,yaw,v,w,cmd_v,cmd_w,mode,planner_ok,plan_poses,plan_duration,cost_time,cost_obstacle,"
            "cost_human_safety\n");
  EXPECT_EQ(stepCsvRow(handMade(), terms),
            "12.500,8.250000,1.500000,0.500000,0.200000,-0.125000,0.250000,0.000000,pass_through,1,2,1.250000,"
            "1.250000,,40.500000\n");
}

}  // namespace
}  // namespace lookout::scenarios
