// The visible-human tracker: a human walking behind a wall is lost and then
// forgotten, velocity comes from the observations, too few beams is not
// enough, and the prediction walks on at constant velocity.

#include "lookout/perception/human_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

using sim::Vec2;

constexpr double kDt = 0.1;  // s, a 10 Hz control step

TEST(HumanTrackerTest, LosesAHumanWhoWalksBehindAWallAndForgetsItAfterTwoSeconds) {
  // Robot at (2, 5) facing +x; a wall x in [5, 5.2], y in [5.5, 9.9]. The
  // human (id 4) walks up the line x = 8 from y = 2 at 1.3 m/s and stops at
  // y = 9. Seen from the robot, the wall's lower end (5, 5.5) is at
  // atan(0.5 / 3) = 9.46 deg; the human's disc reaches down to
  // atan2(y - 5, 6) - asin(0.3 / d) (d its distance):
  //   y = 5.5: 4.76 - 2.84 = 1.9 deg, well clear: visible (t = 2.69 s);
  //   y = 7.0: 18.43 - 2.72 = 15.7 deg, all behind the wall: hidden (t = 3.85 s).
  sim::OccupancyGrid grid = test_worlds::walledGrid(20.0, 10.0);
  test_worlds::fillRect(grid, 5.0, 5.5, 5.2, 9.9);
  const GridRayCaster map(grid);
  const Lidar lidar(LidarConfig{});
  HumanTracker tracker;
  sim::Rng rng(9);
  const Pose2 robot{2.0, 5.0, 0.0};

  double last_seen = -1.0;
  for (int k = 0; k <= 70; ++k) {
    const double t = k * kDt;
    const double y = std::min(2.0 + 1.3 * t, 9.0);
    const std::vector<HumanCircle> humans{{Vec2(8.0, y), 0.3, 4}};
    const auto tracks = tracker.update(t, lidar.fullScan(map, robot, humans, rng), humans, rng);
    if (y <= 5.5) {
      ASSERT_EQ(tracks.size(), 1u) << "t = " << t;
      EXPECT_TRUE(tracks[0].visible) << "t = " << t;
      EXPECT_EQ(tracks[0].id, 4);
      EXPECT_EQ(tracks[0].time_since_seen, 0.0);
    }
    if (!tracks.empty() && tracks[0].visible) last_seen = t;
    if (y >= 7.0) {
      // Lost: kept while unseen for at most the 2 s forget time, then dropped.
      if (t - last_seen <= 2.0 + 1e-9) {
        ASSERT_EQ(tracks.size(), 1u) << "t = " << t;
        EXPECT_FALSE(tracks[0].visible);
        EXPECT_NEAR(tracks[0].time_since_seen, t - last_seen, 1e-9);
      } else {
        EXPECT_TRUE(tracks.empty()) << "t = " << t;
      }
    }
  }
  EXPECT_GT(last_seen, 2.69);
  EXPECT_LT(last_seen, 3.85);
}

TEST(HumanTrackerTest, EstimatesAWalkingHumansVelocityFromObservations) {
  // A human walking at 1.3 m/s along (0.6, 0.8), in plain view: velocity
  // (0.78, 1.04). From observations every 0.1 s the finite difference is
  // exact, so the estimate is the velocity from the second step on.
  const GridRayCaster map(test_worlds::walledGrid(20.0, 20.0));
  const Lidar lidar(LidarConfig{});
  HumanTracker tracker;
  sim::Rng rng(2);
  const Pose2 robot{2.0, 2.0, 0.8};
  const Vec2 velocity(0.78, 1.04);
  std::vector<TrackedHuman> tracks;
  for (int k = 0; k <= 20; ++k) {
    const std::vector<HumanCircle> humans{{Vec2(5.0, 3.0) + velocity * (k * kDt), 0.3, 0}};
    tracks = tracker.update(k * kDt, lidar.fullScan(map, robot, humans, rng), humans, rng);
    ASSERT_EQ(tracks.size(), 1u);
    ASSERT_TRUE(tracks[0].visible);
  }
  EXPECT_LT((tracks[0].velocity - velocity).norm(), 0.1 * velocity.norm());
  EXPECT_NEAR(tracks[0].velocity.x(), 0.78, 1e-9);
  EXPECT_NEAR(tracks[0].velocity.y(), 1.04, 1e-9);

  // The prediction: 3 s at 0.1 s is 31 poses; pose 10 is 1 s ahead:
  // (5, 3) + 2 s * v + 1 s * v = (7.34, 6.12), heading atan2(1.04, 0.78).
  ASSERT_EQ(tracks[0].prediction.size(), 31u);
  EXPECT_NEAR(tracks[0].prediction[10].x, 7.34, 1e-9);
  EXPECT_NEAR(tracks[0].prediction[10].y, 6.12, 1e-9);
  EXPECT_NEAR(tracks[0].prediction[10].yaw, std::atan2(1.04, 0.78), 1e-9);
}

TEST(HumanTrackerTest, SmoothsNoisyObservationsToWithinTenPercent) {
  // Position noise 1 cm per coordinate: a raw finite difference over 0.1 s has
  // noise 0.01 * sqrt 2 / 0.1 = 0.14 m/s (11 % of 1.3 m/s); smoothing with
  // weight 0.3 scales its deviation by sqrt(0.3 / 1.7) = 0.42, to 0.06 m/s.
  TrackerConfig config;
  config.position_noise_stddev = 0.01;
  config.velocity_smoothing = 0.3;
  const GridRayCaster map(test_worlds::walledGrid(20.0, 20.0));
  const Lidar lidar(LidarConfig{});
  HumanTracker tracker(config);
  sim::Rng rng(2);
  const Vec2 velocity(1.3, 0.0);
  std::vector<TrackedHuman> tracks;
  for (int k = 0; k <= 40; ++k) {
    const std::vector<HumanCircle> humans{{Vec2(3.0, 6.0) + velocity * (k * kDt), 0.3, 0}};
    tracks = tracker.update(k * kDt, lidar.fullScan(map, Pose2{2.0, 2.0, 0.8}, humans, rng), humans, rng);
  }
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_LT((tracks[0].velocity - velocity).norm(), 0.1 * velocity.norm());
}

TEST(HumanTrackerTest, TheAlphaBetaFilterFollowsAStopByHand) {
  // No noise, alpha 0.55, beta 0.22. A walker at 1 m/s along x, seen at
  // t = 0, 0.1, 0.2 (x = 3.0, 3.1, 3.2): the first difference gives 1 m/s,
  // the next observation is where the filter predicts it, so nothing moves.
  // At t = 0.3 she has stopped at 3.2: the prediction 3.3 leaves a residual
  // of -0.1, so the position becomes 3.3 - 0.055 = 3.245 and the velocity
  // 1 + (0.22 / 0.1) * (-0.1) = 0.78 m/s. At t = 0.4, still at 3.2: the
  // prediction 3.245 + 0.078 = 3.323, residual -0.123; position
  // 3.323 - 0.06765 = 3.25535, velocity 0.78 - 2.2 * 0.123 = 0.5094 m/s.
  TrackerConfig config;
  config.alpha_beta = true;
  const GridRayCaster map(test_worlds::walledGrid(20.0, 20.0));
  const Lidar lidar(LidarConfig{});
  HumanTracker tracker(config);
  sim::Rng rng(2);
  const double xs[] = {3.0, 3.1, 3.2, 3.2, 3.2};
  std::vector<TrackedHuman> tracks;
  for (int k = 0; k < 5; ++k) {
    const std::vector<HumanCircle> humans{{Vec2(xs[k], 6.0), 0.3, 0}};
    tracks = tracker.update(k * kDt, lidar.fullScan(map, Pose2{2.0, 2.0, 0.8}, humans, rng), humans, rng);
    ASSERT_EQ(tracks.size(), 1u);
    if (k == 2) {
      EXPECT_NEAR(tracks[0].position.x(), 3.2, 1e-9);
      EXPECT_NEAR(tracks[0].velocity.x(), 1.0, 1e-9);
    }
    if (k == 3) {
      EXPECT_NEAR(tracks[0].position.x(), 3.245, 1e-9);
      EXPECT_NEAR(tracks[0].velocity.x(), 0.78, 1e-9);
    }
  }
  EXPECT_NEAR(tracks[0].position.x(), 3.25535, 1e-9);
  EXPECT_NEAR(tracks[0].velocity.x(), 0.5094, 1e-9);
  EXPECT_NEAR(tracks[0].velocity.y(), 0.0, 1e-12);
}

TEST(HumanTrackerTest, TheAlphaBetaFilterHalvesTheVelocityNoiseOfSmoothing) {
  // Position noise 3 cm (the library's variation at its widest), a walker at
  // 1.3 m/s for 30 s: the RMS velocity error over the last 25 s. Smoothing
  // at weight a = 0.5 weighs the newest observation's noise by a / dt and
  // the j-th before it by -a^2 (1 - a)^(j - 1) / dt, so its deviation per
  // axis is 0.03 / 0.1 * a * sqrt(1 + a / (2 - a)) = 0.173 m/s, 0.245 over
  // both; the alpha-beta filter (0.55, 0.22) leaves about a third of that
  // (Kalata's steady state). The test asks for less than 0.6 times smoothing's.
  auto rms = [](bool alpha_beta) {
    TrackerConfig config;
    config.position_noise_stddev = 0.03;
    config.alpha_beta = alpha_beta;
    const GridRayCaster map(test_worlds::walledGrid(50.0, 20.0));
    const Lidar lidar(LidarConfig{});
    HumanTracker tracker(config);
    sim::Rng rng(4);
    const Vec2 velocity(1.3, 0.0);
    double sum = 0.0;
    int n = 0;
    for (int k = 0; k <= 300; ++k) {
      const std::vector<HumanCircle> humans{{Vec2(3.0, 6.0) + velocity * (k * 0.1), 0.3, 0}};
      const Pose2 robot{2.0 + 1.3 * k * 0.1, 2.0, 0.8};  // alongside, so she stays in view
      const auto tracks = tracker.update(k * 0.1, lidar.fullScan(map, robot, humans, rng), humans, rng);
      if (k >= 50 && tracks.size() == 1) {
        sum += (tracks[0].velocity - velocity).squaredNorm();
        ++n;
      }
    }
    EXPECT_GT(n, 200);
    return std::sqrt(sum / n);
  };
  const double smoothing = rms(false);
  const double filtered = rms(true);
  EXPECT_NEAR(smoothing, 0.245, 0.03);
  EXPECT_LT(filtered, 0.6 * smoothing) << smoothing;
}

TEST(HumanTrackerTest, NeedsMinBeamsRaysOnTheHuman) {
  // 36 rays over 270 deg: 7.714 deg apart, ray 17 at -3.86 deg and ray 18 at
  // +3.86 deg. A 0.3 m human 3 m straight ahead spans asin(0.1) = 5.74 deg
  // either side: exactly those 2 rays hit it.
  const GridRayCaster map(test_worlds::walledGrid(20.0, 20.0));
  LidarConfig config;
  config.rays = 36;
  const Lidar lidar(config);
  sim::Rng rng(1);
  const std::vector<HumanCircle> humans{{Vec2(8.0, 5.0), 0.3, 0}};
  const Scan scan = lidar.fullScan(map, Pose2{5.0, 5.0, 0.0}, humans, rng);
  EXPECT_FALSE(humanVisible(scan, humans[0], 0, 3));
  EXPECT_TRUE(humanVisible(scan, humans[0], 0, 2));

  TrackerConfig two_beams;
  two_beams.min_beams = 2;
  EXPECT_TRUE(HumanTracker().update(0.0, scan, humans, rng).empty());
  EXPECT_EQ(HumanTracker(two_beams).update(0.0, scan, humans, rng).size(), 1u);
}

TEST(HumanTrackerTest, RejectsConfigsItCannotUse) {
  auto refused = [](const TrackerConfig& config) { return test_worlds::refusedField<HumanTracker>(config); };
  EXPECT_EQ(refused(TrackerConfig{}), "");
  TrackerConfig config;
  config.min_beams = 0;
  EXPECT_EQ(refused(config), "tracker.min_beams");
  config = TrackerConfig{};
  config.prediction_dt = 0.0;
  EXPECT_EQ(refused(config), "tracker.prediction_dt");
  config = TrackerConfig{};
  config.velocity_smoothing = 0.0;  // the estimate would never move from the first difference
  EXPECT_EQ(refused(config), "tracker.velocity_smoothing");
  config.velocity_smoothing = 1.0;
  EXPECT_EQ(refused(config), "");
  config = TrackerConfig{};
  config.position_noise_stddev = -1.0;
  EXPECT_EQ(refused(config), "tracker.position_noise_stddev");
  // Zero is a use: forget a human as soon as it is out of sight, predict only its current pose.
  config = TrackerConfig{};
  config.forget_time = 0.0;
  config.prediction_horizon = 0.0;
  EXPECT_EQ(refused(config), "");
}

TEST(HumanTrackerTest, ZeroForgetTimeAndHorizonReportOnlyWhatIsInSight) {
  const GridRayCaster map(test_worlds::walledGrid(10.0, 10.0));
  LidarConfig lidar_config;
  lidar_config.range_noise_stddev = 0.0;
  const Lidar lidar(lidar_config);
  TrackerConfig config;
  config.forget_time = 0.0;
  config.prediction_horizon = 0.0;
  HumanTracker tracker(config);
  sim::Rng rng(1);
  const Pose2 robot{2.0, 5.0, 0.0};
  const std::vector<HumanCircle> seen = {{Vec2(5.0, 5.0), 0.3, 7}};
  auto tracks = tracker.update(0.0, lidar.fullScan(map, robot, seen, rng), seen, rng);
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].prediction.size(), 1u);  // the current pose only
  // Out of sight (behind the robot, outside 270 deg) one step later: dropped at once.
  const std::vector<HumanCircle> behind = {{Vec2(0.5, 5.0), 0.3, 7}};
  tracks = tracker.update(kDt, lidar.fullScan(map, robot, behind, rng), behind, rng);
  EXPECT_TRUE(tracks.empty());
}

}  // namespace
}  // namespace lookout::perception
