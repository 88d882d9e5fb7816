// The metrics of summary.json on scripted runs whose answers are worked out
// on paper: a robot driving straight at 1 m/s past a standing person, a
// person walking head-on into the robot, a robot that turns before it drives.
// The recorder is fed the samples the episode would give it (physics steps
// every 0.01 s, control steps every 0.1 s). The robot's radius is 0.34 m,
// the person's 0.3 m, so the sum of radii is 0.64 m.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lookout/scenarios/metrics.hpp"
#include "lookout/scenarios/time_to_collision.hpp"

namespace lookout::scenarios {
namespace {

constexpr double kDt = 0.01;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Scripted {
  sim::Pose2 robot;
  sim::Vec2 robot_velocity = sim::Vec2::Zero();
  double turn_rate = 0.0;
  sim::Vec2 person = sim::Vec2::Zero();
  sim::Vec2 person_velocity = sim::Vec2::Zero();
  sim::Vec2 robot_force = sim::Vec2::Zero();
  bool robot_sees = false;
  bool person_sees = false;
};

// Physics step k (k = 0: the start, dt 0); every tenth also a control step.
void feed(MetricsRecorder& recorder, int k, const Scripted& s) {
  PhysicsSample sample;
  sample.dt = k == 0 ? 0.0 : kDt;
  sample.robot = s.robot;
  sample.robot_velocity = s.robot_velocity;
  sample.turn_rate = s.turn_rate;
  sample.humans.push_back({s.person, s.person_velocity, s.robot_force});
  recorder.physicsStep(sample);
  if (k % 10 != 0) return;
  StepRecord record;
  record.index = k / 10;
  record.time = k * kDt;
  record.robot = s.robot;
  record.robot_radius = 0.34;
  record.twist.v = s.robot_velocity.norm();
  HumanRecord human;
  human.position = s.person;
  human.velocity = s.person_velocity;
  human.radius = 0.3;
  human.visible = s.robot_sees;
  human.sees_robot = s.person_sees;
  record.humans.push_back(human);
  recorder.controlStep(record);
}

MetricsRecorder recorder(const sim::Pose2& goal) { return MetricsRecorder({"p"}, 0.34, {0.3}, goal); }

TEST(TimeToCollision, CentreDiscsUnderConstantVelocity) {
  // Head-on at 2 m/s closing, centres 10 m apart: they touch at 0.64 m,
  // after (10 - 0.64) / 2 = 4.68 s.
  EXPECT_NEAR(timeToCollision({0, 0}, {1, 0}, 0.34, {10, 0}, {-1, 0}, 0.3), 4.68, 1e-12);
  // Crossing at right angles: robot (0,0) at (1,0), person (5,-5) at (0,1):
  // d = (5,-5) + t (-1,1), |d| = sqrt(2) (5 - t) = 0.64 at t = 5 - 0.64/sqrt(2).
  EXPECT_NEAR(timeToCollision({0, 0}, {1, 0}, 0.34, {5, -5}, {0, 1}, 0.3), 5.0 - 0.64 / std::sqrt(2.0), 1e-12);
  // Overlapping: 0. Moving apart, or passing 1 m wide of each other: never.
  EXPECT_EQ(timeToCollision({0, 0}, {0, 0}, 0.34, {0.5, 0}, {0, 0}, 0.3), 0.0);
  EXPECT_EQ(timeToCollision({0, 0}, {-1, 0}, 0.34, {5, 0}, {0, 0}, 0.3), kInf);
  EXPECT_EQ(timeToCollision({0, 0}, {1, 0}, 0.34, {5, 1}, {0, 0}, 0.3), kInf);
}

// The robot drives from (0, 0) along +x at 1 m/s for 10 s, then stands 2 s
// at (10, 0); the person stands at (5, 1). Goal (10.5, 0).
Summary passBy() {
  MetricsRecorder m = recorder({10.5, 0.0, 0.0});
  m.setShortestPath(8.0);
  for (int k = 0; k <= 1200; ++k) {
    Scripted s;
    const bool driving = k <= 1000;
    s.robot = {std::min(k, 1000) * kDt, 0.0, 0.0};
    s.robot_velocity = driving ? sim::Vec2(1.0, 0.0) : sim::Vec2::Zero();
    s.person = {5.0, 1.0};
    feed(m, k, s);
  }
  return m.finish({EndReason::TimeLimit, 12.0}, {}, false);
}

TEST(Metrics, PassByDistancesAndProxemicBands) {
  const Summary s = passBy();
  const HumanMetrics& h = s.humans[0];
  // Closest when abreast, at x = 5 (t = 5 s): 1 m, clearance 1 - 0.64.
  EXPECT_NEAR(s.min_human_distance_m, 1.0, 1e-12);
  EXPECT_NEAR(s.min_human_clearance_m, 0.36, 1e-12);
  EXPECT_NEAR(h.closest_time_s, 5.0, 1e-9);
  // The clearance is below 0.45 m while the distance is below 1.09 m:
  // |x - 5| < sqrt(1.09^2 - 1) = 0.4337, samples x = 4.57 .. 5.43: 87 of
  // 0.01 s. Below 1.2 m (distance 1.84): |x - 5| < 1.5445, 3.46 .. 6.54,
  // 309 samples. Below 3.6 m (4.24): |x - 5| < 4.1204, 0.88 .. 9.12, 825
  // samples. Over 12 s, the bands apart: 0.87, 3.09 - 0.87, 8.25 - 3.09.
  EXPECT_NEAR(s.time_fraction_intimate, 0.87 / 12, 1e-9);
  EXPECT_NEAR(s.time_fraction_personal, 2.22 / 12, 1e-9);
  EXPECT_NEAR(s.time_fraction_social, 5.16 / 12, 1e-9);
  EXPECT_NEAR(s.time_fraction_clearance_under_1_2m, 3.09 / 12, 1e-9);
  // One pass: each band entered once.
  EXPECT_EQ(s.intimate_space_intrusions, 1);
  EXPECT_EQ(s.personal_space_intrusions, 1);
  EXPECT_EQ(s.social_space_intrusions, 1);
  // The closest person's distance sqrt((x - 5)^2 + 1): its integral over the
  // drive is 2 * [u sqrt(u^2 + 1) + asinh u] / 2 at u = 5, = 27.8075 m s;
  // then 2 s at sqrt(26) = 5.0990 m. Mean over 12 s; the maximum sqrt(26).
  const double drive = 5.0 * std::sqrt(26.0) + std::asinh(5.0);
  EXPECT_NEAR(s.avg_closest_human_distance_m, (drive + 2.0 * std::sqrt(26.0)) / 12, 1e-4);
  EXPECT_NEAR(s.max_closest_human_distance_m, std::sqrt(26.0), 1e-12);
  // Never on a collision course (the line y = 0 passes 1 m from the person).
  EXPECT_EQ(s.min_time_to_collision_s, kInf);
  EXPECT_EQ(s.robot_on_person_collisions + s.person_on_robot_collisions, 0);
}

TEST(Metrics, PassByPath) {
  const Summary s = passBy();
  EXPECT_NEAR(s.path_length_m, 10.0, 1e-9);
  EXPECT_NEAR(s.path_length_ratio, 10.0 / 8.0, 1e-9);
  EXPECT_EQ(s.cumulative_heading_change_rad, 0.0);
  EXPECT_EQ(s.path_irregularity_rad_m, 0.0);  // it faced the goal from the start
  // One change of velocity, 1 m/s to 0 in one step: sum |dv| = 1 over 12 s.
  // The acceleration goes 0, -100, 0 m/s^2: sum |da| = 200 over 12 s.
  EXPECT_NEAR(s.mean_acceleration_m_s2, 1.0 / 12, 1e-9);
  EXPECT_NEAR(s.mean_jerk_m_s3, 200.0 / 12, 1e-6);
  // Standing from t = 10.01 to 12: 200 steps of 0.01 s.
  EXPECT_NEAR(s.time_not_moving_s, 2.0, 1e-9);
  EXPECT_NEAR(s.final_distance_to_goal_m, 0.5, 1e-12);
  EXPECT_NEAR(s.mean_speed, 10.0 / 12, 1e-9);
}

// The person walks from (10.02, 0) at 1.5 m/s towards the robot, which
// drives from (0, 0) at 1 m/s: the centres close at 2.5 m/s. The robot sees
// the person from t = 1 s, the person the robot from t = 2 s. Until they
// touch, the robot's social force on the person is (0.5, 0) m/s^2, against
// its walk. At contact both stop, and stay 1 s.
Summary headOn() {
  MetricsRecorder m = recorder({20.0, 0.0, 0.0});
  // Contact (clearance <= 0.01, distance <= 0.65): 10.02 - 2.5 t <= 0.65,
  // t >= 3.748, the sample k = 375 (0.645 m); k = 374 gives 0.67 m.
  for (int k = 0; k <= 475; ++k) {
    const double t = std::min(k, 375) * kDt;
    Scripted s;
    const bool walking = k < 375;
    s.robot = {t, 0.0, 0.0};
    s.robot_velocity = walking ? sim::Vec2(1.0, 0.0) : sim::Vec2::Zero();
    s.person = {10.02 - 1.5 * t, 0.0};
    s.person_velocity = walking ? sim::Vec2(-1.5, 0.0) : sim::Vec2::Zero();
    s.robot_force = walking && k > 0 ? sim::Vec2(0.5, 0.0) : sim::Vec2::Zero();
    s.robot_sees = k >= 100;
    s.person_sees = k >= 200;
    feed(m, k, s);
  }
  return m.finish({EndReason::TimeLimit, 4.75}, {}, false);
}

TEST(Metrics, HeadOnTimeToCollisionAndSurprise) {
  const Summary s = headOn();
  const HumanMetrics& h = s.humans[0];
  // At a control step t while walking: (10.02 - 2.5 t - 0.64) / 2.5 =
  // 3.752 - t. The last one walking is t = 3.7: 0.052 s. Stopped, never.
  EXPECT_NEAR(s.min_time_to_collision_s, 0.052, 1e-9);
  // The robot's first sight, t = 1: 10.02 - 2.5 = 7.52 m, 2.752 s, 1 m/s.
  ASSERT_TRUE(h.robot_saw.happened);
  EXPECT_NEAR(h.robot_saw.time_s, 1.0, 1e-12);
  EXPECT_NEAR(h.robot_saw.distance_m, 7.52, 1e-9);
  EXPECT_NEAR(h.robot_saw.time_to_collision_s, 2.752, 1e-9);
  EXPECT_NEAR(h.robot_saw.robot_speed, 1.0, 1e-12);
  // The person's, t = 2: 5.02 m, 1.752 s.
  ASSERT_TRUE(h.person_saw.happened);
  EXPECT_NEAR(h.person_saw.distance_m, 5.02, 1e-9);
  EXPECT_NEAR(h.person_saw.time_to_collision_s, 1.752, 1e-9);
  EXPECT_NEAR(s.min_first_sees_robot_distance_m, 5.02, 1e-9);
  // Closest at contact, t = 3.75 (0.645 m): 2.75 s after the robot's first
  // sight.
  EXPECT_NEAR(s.min_human_distance_m, 0.645, 1e-9);
  EXPECT_NEAR(h.closest_time_s, 3.75, 1e-9);
  EXPECT_NEAR(s.min_time_first_seen_to_closest_s, 2.75, 1e-9);
}

TEST(Metrics, HeadOnCollisionIsThePersonsAndItsStepsCount) {
  const Summary s = headOn();
  // The person closed at 1.5 m/s, the robot at 1: the person ran in. In
  // contact from k = 375 to 475: 101 physics steps.
  EXPECT_EQ(s.person_on_robot_collisions, 1);
  EXPECT_EQ(s.robot_on_person_collisions, 0);
  EXPECT_EQ(s.person_on_robot_contact_steps, 101);
  EXPECT_EQ(s.robot_on_person_contact_steps, 0);
}

TEST(Metrics, HeadOnSocialForceAndWork) {
  const Summary s = headOn();
  // |f| = 0.5 m/s^2 on the 374 steps k = 1 .. 374: 0.5 * 3.74 = 1.87 m/s.
  // |f . v| = 0.5 * 1.5 = 0.75 W/kg over 3.74 s: 2.805 J/kg.
  EXPECT_NEAR(s.social_force_on_humans_m_s, 1.87, 1e-9);
  EXPECT_NEAR(s.social_work_on_humans, 2.805, 1e-9);
}

TEST(Metrics, TurningMoreThanTheGoalNeedsIsIrregular) {
  // Facing +y at the start with the goal along +x: the least turn is pi/2.
  // The robot turns to -0.1 rad (pi/2 + 0.1), back to 0 (0.1 more), then
  // drives 5 m: (pi/2 + 0.2 - pi/2) / 5 = 0.04 rad/m.
  MetricsRecorder m = recorder({5.0, 0.0, 0.0});
  int k = 0;
  const double half_pi = std::acos(0.0);
  for (; k <= 100; ++k) {  // pi/2 -> -0.1 in 100 steps
    Scripted s;
    s.robot = {0.0, 0.0, half_pi - k * (half_pi + 0.1) / 100};
    s.turn_rate = -1.0;
    s.person = {20, 20};
    feed(m, k, s);
  }
  for (int j = 1; j <= 10; ++j, ++k) {  // -0.1 -> 0
    Scripted s;
    s.robot = {0.0, 0.0, -0.1 + j * 0.01};
    s.turn_rate = 1.0;
    s.person = {20, 20};
    feed(m, k, s);
  }
  for (int j = 1; j <= 500; ++j, ++k) {
    Scripted s;
    s.robot = {j * kDt, 0.0, 0.0};
    s.robot_velocity = {1.0, 0.0};
    s.person = {20, 20};
    feed(m, k, s);
  }
  const Summary s = m.finish({EndReason::Goal, k * kDt}, {}, true);
  EXPECT_NEAR(s.cumulative_heading_change_rad, half_pi + 0.2, 1e-9);
  EXPECT_NEAR(s.path_irregularity_rad_m, 0.2 / 5.0, 1e-9);
  EXPECT_EQ(s.time_not_moving_s, 0.0);  // turning in place is moving
}

TEST(Metrics, NoHumansLeavesTheHumanMetricsUnmeasured) {
  MetricsRecorder m({}, 0.34, {}, {1.0, 0.0, 0.0});
  PhysicsSample sample;
  m.physicsStep(sample);
  const Summary s = m.finish({EndReason::NoPath, 0.0}, {}, false);
  EXPECT_EQ(s.min_human_distance_m, kInf);
  EXPECT_EQ(s.avg_closest_human_distance_m, kInf);
  EXPECT_EQ(s.min_time_to_collision_s, kInf);
  EXPECT_EQ(s.shortest_path_length_m, kInf);
  EXPECT_EQ(s.path_irregularity_rad_m, kInf);  // no path travelled
}

}  // namespace
}  // namespace lookout::scenarios
