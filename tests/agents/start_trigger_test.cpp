// Each start trigger fires at the step worked out by hand. World steps are
// 0.01 s; beforePhysics at step k is called with t = 0.01 k.

#include "lookout/agents/triggers/at_time.hpp"
#include "lookout/agents/triggers/robot_crosses.hpp"
#include "lookout/agents/triggers/robot_within.hpp"

#include <gtest/gtest.h>

#include "agents_fixture.hpp"

namespace lookout::agents {
namespace {

using testing::SmallWorld;

// A human at the origin that walks to (0, 5) once triggered.
HumanConfig triggered(const StartTrigger& trigger) {
  HumanConfig human = testing::walker({0.0, 0.0}, {{0.0, 5.0}});
  human.trigger = trigger;
  return human;
}

SmallWorld openWorld() { return SmallWorld(testing::freeGrid(40.0, 20.0, 0.1, {-15.0, -10.0})); }

// Steps until the human starts (or max_steps); returns the step index k whose
// beforePhysics started it, -1 if none. robot(k) is the robot's centre at step k.
template <class RobotPath>
int stepOfStart(SmallWorld& w, Crowd& crowd, int max_steps, RobotPath robot) {
  for (int k = 0; k < max_steps; ++k) {
    step(w, crowd, testing::robotAt(robot(k)));
    if (crowd.states()[0].started) return k;
    // Until then it stands still at its start.
    EXPECT_EQ(crowd.states()[0].position, Vec2(0.0, 0.0));
    EXPECT_EQ(crowd.states()[0].velocity, Vec2(0.0, 0.0));
  }
  return -1;
}

TEST(StartTrigger, ImmediatelyStartsAtTheFirstStep) {
  SmallWorld w = openWorld();
  Crowd crowd({triggered({})}, w.world, w.field);
  EXPECT_EQ(stepOfStart(w, crowd, 10, [](int) { return Vec2(10.0, 0.0); }), 0);
  EXPECT_EQ(crowd.states()[0].start_time, 0.0);
  EXPECT_TRUE(crowd.states()[0].active);
}

TEST(StartTrigger, AtTimeFiresAtTheFirstStepAtOrAfterIt) {
  // time_s = 1.234: steps are at 1.23 (before) and 1.24 (after), so k = 124.
  SmallWorld w = openWorld();
  Crowd crowd({triggered(atTime(1.234))}, w.world, w.field);
  EXPECT_EQ(stepOfStart(w, crowd, 400, [](int) { return Vec2(10.0, 0.0); }), 124);
  EXPECT_NEAR(crowd.states()[0].start_time, 1.24, 1e-12);
  // Started at step 124, it has already moved during that step.
  EXPECT_GT(crowd.states()[0].position.y(), 0.0);
}

TEST(StartTrigger, RobotWithinFiresWhenTheRobotComesThatClose) {
  // The robot drives from (10, 0) towards the human at 0.6 m/s: its distance
  // at step k is 10 - 0.006 k, within 3 m once k >= 7 / 0.006 = 1166.7, so at
  // k = 1167 (distance 2.998 m; at k = 1166 it is 3.004 m).
  SmallWorld w = openWorld();
  Crowd crowd({triggered(robotWithin(3.0))}, w.world, w.field);
  EXPECT_EQ(stepOfStart(w, crowd, 2000, [](int k) { return Vec2(10.0 - 0.006 * k, 0.0); }), 1167);
}

TEST(StartTrigger, RobotCrossesLineFiresOnTheStepThatCrossesIt) {
  // Line x = 5 from y = -1 to y = 1. The robot drives along y = 0 from x = 0 at
  // 0.6 m/s: x = 0.006 k, past 5 once k > 833.3, so k = 834 (4.998 -> 5.004).
  SmallWorld w = openWorld();
  Crowd crowd({triggered(robotCrosses({{5.0, -1.0}, {5.0, 1.0}}))}, w.world, w.field);
  EXPECT_EQ(stepOfStart(w, crowd, 2000, [](int k) { return Vec2(0.006 * k, 0.0); }), 834);
}

TEST(StartTrigger, RobotCrossesLineIgnoresPassingBesideItsEnd) {
  // The same drive along y = 1.5, beside the line's end at y = 1, to x = 12:
  // it crosses the line x = 5, never the segment.
  SmallWorld w = openWorld();
  Crowd crowd({triggered(robotCrosses({{5.0, -1.0}, {5.0, 1.0}}))}, w.world, w.field);
  EXPECT_EQ(stepOfStart(w, crowd, 2000, [](int k) { return Vec2(0.006 * k, 1.5); }), -1);
}

TEST(StartTrigger, RobotCrossesLineNeedsAPreviousPosition) {
  // At the first step the robot already stands beyond the line: no crossing
  // has been seen, so nothing fires; stepping back over it fires.
  const StartTrigger trigger = robotCrosses({{5.0, -1.0}, {5.0, 1.0}});
  EXPECT_FALSE(trigger.fires({0.0, {0, 0}, {6.0, 0.0}, std::nullopt}));
  EXPECT_TRUE(trigger.fires({0.0, {0, 0}, {4.9, 0.0}, Vec2(6.0, 0.0)}));
}

TEST(RobotCrossesLine, OneCrossingFiresOnceEvenWhenAStepLandsOnTheLine) {
  // Line x = 0 from (0, 0) to (0, 2); points left of a->b have x < 0.
  const sim::Segment line{{0.0, 0.0}, {0.0, 2.0}};
  EXPECT_TRUE(robotCrossesLine(line, {-0.1, 1.0}, {0.1, 1.0}));
  EXPECT_TRUE(robotCrossesLine(line, {0.1, 1.0}, {-0.1, 1.0}));  // either way
  // Landing on the line counts as still on the left; leaving it rightwards crosses.
  EXPECT_FALSE(robotCrossesLine(line, {-0.1, 1.0}, {0.0, 1.0}));
  EXPECT_TRUE(robotCrossesLine(line, {0.0, 1.0}, {0.1, 1.0}));
  // Through the end point itself counts; beside it (y = 2.1) does not.
  EXPECT_TRUE(robotCrossesLine(line, {-0.1, 2.0}, {0.1, 2.0}));
  EXPECT_FALSE(robotCrossesLine(line, {-0.1, 2.1}, {0.1, 2.1}));
  // Staying on one side.
  EXPECT_FALSE(robotCrossesLine(line, {-0.5, 1.0}, {-0.1, 3.0}));
  // A degenerate line is never crossed.
  EXPECT_FALSE(robotCrossesLine({{1.0, 1.0}, {1.0, 1.0}}, {0.0, 1.0}, {2.0, 1.0}));
}

}  // namespace
}  // namespace lookout::agents
