// Replaying a recorded track: interpolation in time, standing before the
// first row and after the last, the body moved by Box2D to the track's
// points, and the switch to the social force when the robot comes close.

#include <gtest/gtest.h>

#include <algorithm>

#include "agents_fixture.hpp"
#include "lookout/agents/track.hpp"
#include "lookout/agents/track_player.hpp"
#include "lookout/agents/triggers/at_time.hpp"

namespace lookout::agents {
namespace {

using testing::SmallWorld;

constexpr double kDt = 0.01;  // the world's default step
// Box2D keeps positions in float: 1e-4 m is a few of its ulps at 10 m.
constexpr double kFloat = 1e-4;

TrackConfig track(std::vector<std::pair<double, Vec2>> rows) {
  TrackConfig t;
  t.file = "test.csv";
  for (const auto& [time, position] : rows) t.points.push_back({time, position, 0});
  return t;
}

HumanConfig recorded(TrackConfig t) {
  HumanConfig h;
  h.name = "recorded";
  h.preferred_speed = 1.0;
  h.start = t.points.front().position;
  h.track = std::move(t);
  return h;
}

SmallWorld openWorld() { return SmallWorld(testing::freeGrid(30.0, 30.0, 0.1, {-15.0, -15.0})); }

void run(SmallWorld& w, Crowd& crowd, int steps, const RobotView& robot = testing::robotAt({-50.0, -50.0})) {
  for (int k = 0; k < steps; ++k) step(w, crowd, robot);
}

TEST(TrackSampling, InterpolatesLinearlyWithTheSegmentsVelocity) {
  // (0 s, (0, 0)) -> (2 s, (2, 0)): at 0.5 s a quarter of the way, x = 0.5,
  // moving 2 m / 2 s = 1 m/s.
  const TrackConfig t = track({{0.0, {0.0, 0.0}}, {2.0, {2.0, 0.0}}});
  const TrackSample s = sampleTrack(t, 0.5);
  EXPECT_EQ(s.phase, TrackPhase::Playing);
  EXPECT_DOUBLE_EQ(s.position.x(), 0.5);
  EXPECT_DOUBLE_EQ(s.position.y(), 0.0);
  EXPECT_DOUBLE_EQ(s.velocity.x(), 1.0);
  EXPECT_DOUBLE_EQ(s.velocity.y(), 0.0);
}

TEST(TrackSampling, UnevenRowsUseTheSegmentAroundTheTime) {
  // (0, (0, 0)), (1, (1, 0)), (3, (1, 4)): at 2 s half of the second
  // segment, (1, 2), at 4 m / 2 s = 2 m/s up.
  const TrackConfig t = track({{0.0, {0.0, 0.0}}, {1.0, {1.0, 0.0}}, {3.0, {1.0, 4.0}}});
  const TrackSample s = sampleTrack(t, 2.0);
  EXPECT_DOUBLE_EQ(s.position.x(), 1.0);
  EXPECT_DOUBLE_EQ(s.position.y(), 2.0);
  EXPECT_DOUBLE_EQ(s.velocity.y(), 2.0);
  // On a row: the segment that starts there.
  EXPECT_DOUBLE_EQ(sampleTrack(t, 1.0).velocity.y(), 2.0);
}

TEST(TrackSampling, StandsAtTheEndsOutsideTheRows) {
  const TrackConfig t = track({{1.0, {0.0, 0.0}}, {2.0, {1.0, 0.0}}});
  const TrackSample before = sampleTrack(t, 0.5);
  EXPECT_EQ(before.phase, TrackPhase::Before);
  EXPECT_EQ(before.position, Vec2(0.0, 0.0));
  EXPECT_EQ(before.velocity, Vec2::Zero());
  const TrackSample after = sampleTrack(t, 2.0);
  EXPECT_EQ(after.phase, TrackPhase::After);
  EXPECT_EQ(after.position, Vec2(1.0, 0.0));
  EXPECT_EQ(after.velocity, Vec2::Zero());
}

TEST(TrackSampling, ALoopStartsOverAfterItsSpan) {
  // Span 2 s: 2.5 s plays as 0.5 s, halfway along the first segment.
  TrackConfig t = track({{0.0, {0.0, 0.0}}, {1.0, {1.0, 0.0}}, {2.0, {0.0, 0.05}}});
  t.loop = true;
  const TrackSample s = sampleTrack(t, 2.5);
  EXPECT_EQ(s.phase, TrackPhase::Playing);
  EXPECT_NEAR(s.position.x(), 0.5, 1e-12);
  EXPECT_NEAR(s.position.y(), 0.0, 1e-12);
}

TEST(TrackPlayback, TheBodyIsWhereTheTrackSaysAtItsSpeed) {
  // The same track in the world: 50 steps of 0.01 s reach t = 0.5 s, x = 0.5.
  SmallWorld w = openWorld();
  Crowd crowd({recorded(track({{0.0, {0.0, 0.0}}, {2.0, {2.0, 0.0}}}))}, w.world, w.field);
  run(w, crowd, 50);
  const HumanState& s = crowd.states()[0];
  EXPECT_TRUE(s.replaying);
  EXPECT_TRUE(s.active);
  EXPECT_NEAR(s.position.x(), 0.5, kFloat);
  EXPECT_NEAR(s.position.y(), 0.0, kFloat);
  EXPECT_NEAR(s.velocity.x(), 1.0, kFloat);
  EXPECT_NEAR(s.yaw, 0.0, 1e-6);
  EXPECT_EQ(crowd.forces()[0].total(), Vec2::Zero());  // pushed by nothing
}

TEST(TrackPlayback, TheOffsetShiftsTheFilesClock) {
  // time_offset 1: the person starts where the track is at 1 s, (1, 0), and
  // at t = 0.5 s the file's 1.5 s is played, x = 1.5.
  TrackConfig t = track({{0.0, {0.0, 0.0}}, {2.0, {2.0, 0.0}}});
  t.time_offset = 1.0;
  SmallWorld w = openWorld();
  Crowd crowd({recorded(t)}, w.world, w.field);
  EXPECT_EQ(crowd.configs()[0].start, Vec2(1.0, 0.0));
  run(w, crowd, 50);
  EXPECT_NEAR(crowd.states()[0].position.x(), 1.5, kFloat);
}

TEST(TrackPlayback, InactiveBeforeTheFirstRowAndAfterTheLast) {
  // Rows at 1 s and 2 s: standing at (0, 0) until 1 s, at x = 0.5 at 1.5 s,
  // standing at (1, 0) from 2 s.
  SmallWorld w = openWorld();
  Crowd crowd({recorded(track({{1.0, {0.0, 0.0}}, {2.0, {1.0, 0.0}}}))}, w.world, w.field);
  run(w, crowd, 50);
  const HumanState& s = crowd.states()[0];
  EXPECT_TRUE(s.started);
  EXPECT_FALSE(s.active);
  EXPECT_NEAR(s.position.x(), 0.0, kFloat);
  run(w, crowd, 100);
  EXPECT_TRUE(s.active);
  EXPECT_NEAR(s.position.x(), 0.5, kFloat);
  run(w, crowd, 100);
  EXPECT_FALSE(s.active);
  EXPECT_TRUE(s.finished);
  EXPECT_NEAR(s.position.x(), 1.0, kFloat);
  EXPECT_NEAR(s.velocity.norm(), 0.0, kFloat);
}

TEST(TrackPlayback, WaitsForItsTrigger) {
  // at_time 1: the file's 0 s is played at 1 s, so at 1.5 s x = 0.5.
  HumanConfig h = recorded(track({{0.0, {0.0, 0.0}}, {2.0, {2.0, 0.0}}}));
  h.trigger = atTime(1.0);
  SmallWorld w = openWorld();
  Crowd crowd({h}, w.world, w.field);
  run(w, crowd, 150);
  EXPECT_NEAR(crowd.states()[0].position.x(), 0.5, kDt + kFloat);  // the trigger's step may round
}

// A recorded person walking at 1 m/s along y = 0 from x = 0 to 6 towards a
// robot standing at (3, 0); each step's least centre distance and whether
// they touched.
struct Meeting {
  double min_distance = 1e9;
  bool touched = false;
  double switched_at_x = -1.0;  // where the replay ended, -1: never
  Vec2 end = Vec2::Zero();
};

Meeting meetStandingRobot(double within) {
  TrackConfig t = track({{0.0, {0.0, 0.0}}, {6.0, {6.0, 0.0}}});
  t.switch_to_social_force.within = within;
  SmallWorld w = openWorld();
  Crowd crowd({recorded(t)}, w.world, w.field);
  const sim::BodyId robot = w.world.addRobot({3.0, 0.0, 0.0}, 0.34);
  Meeting m;
  for (int k = 0; k < 1200; ++k) {
    const sim::Pose2 pose = w.world.pose(robot);
    step(w, crowd, {pose, w.world.linearVelocity(robot), 0.34});
    const HumanState& s = crowd.states()[0];
    if (m.switched_at_x < 0.0 && !s.replaying) m.switched_at_x = s.position.x();
    m.min_distance = std::min(m.min_distance, (s.position - w.world.pose(robot).position()).norm());
    m.touched = m.touched || w.world.touching(robot, crowd.body(0));
  }
  m.end = crowd.states()[0].position;
  return m;
}

TEST(TrackSwitch, TheRecordingAloneWalksIntoTheRobot) {
  // Without the switch the recording goes through (3, 0): the bodies meet.
  const Meeting m = meetStandingRobot(0.0);
  EXPECT_LT(m.switched_at_x, 0.0);
  EXPECT_TRUE(m.touched);
  EXPECT_LT(m.min_distance, 0.3 + 0.34 + 0.01);
}

TEST(TrackSwitch, WithinTheDistanceTheSocialForceWalksAroundTheRobot) {
  // within 1.5: the replay ends the first step the robot is 1.5 m away, at
  // x = 3 - 1.5 = 1.5 (one step of 1 cm late at most); the person then walks
  // the rest of its track (to (6, 0)) by the social force, round the robot.
  const Meeting m = meetStandingRobot(1.5);
  EXPECT_NEAR(m.switched_at_x, 1.51, 0.011);
  EXPECT_FALSE(m.touched);
  EXPECT_GT(m.min_distance, 0.3 + 0.34);
  EXPECT_LT((m.end - Vec2(6.0, 0.0)).norm(), 0.2);
}

}  // namespace
}  // namespace lookout::agents
