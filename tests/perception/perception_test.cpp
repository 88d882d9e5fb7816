// The whole control step: both scans, the tracker and both detectors wired
// together, replayable from the seed, and the static detection that
// `lookout detect` runs.

#include "lookout/perception/perception.hpp"

#include <gtest/gtest.h>

#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

using sim::Vec2;

// The side-opening corridor of invisible_humans_test, with a human walking
// along the corridor ahead of the robot.
sim::OccupancyGrid corridor() {
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 0.0, 2.0, 4.0, 6.0);
  test_worlds::fillRect(grid, 5.0, 2.0, 10.0, 6.0);
  return grid;
}

TEST(PerceptionTest, OneStepFillsEveryPart) {
  const sim::DistanceField field(corridor());
  Perception perception(PerceptionConfig{}, field);
  sim::Rng rng(4);
  const std::vector<HumanCircle> humans{{Vec2(6.0, 1.0), 0.3, 0}};
  const PerceptionResult r = perception.update(0.0, Pose2{1.0, 1.0, 0.0}, humans, rng);
  EXPECT_EQ(r.full_scan.ranges.size(), 721u);
  EXPECT_EQ(r.full_scan.hit_human.size(), 721u);
  EXPECT_EQ(r.map_scan.ranges.size(), 1081u);
  ASSERT_EQ(r.humans.size(), 1u);
  EXPECT_TRUE(r.humans[0].visible);
  EXPECT_EQ(r.visibleCount(), 1);
  // The map scan ignores the human: the invisible human of the empty corridor
  // (worked out in invisible_humans_test) and its wall passage.
  ASSERT_EQ(r.invisible_humans.size(), 1u);
  EXPECT_NEAR(r.invisible_humans[0].position.x(), 4.425523, 1e-6);
  EXPECT_EQ(r.passage.kind, PassageKind::Wall);

  const PerceptionResult still = perception.detect(Pose2{1.0, 1.0, 0.0});
  EXPECT_TRUE(still.full_scan.empty());
  EXPECT_TRUE(still.humans.empty());
  EXPECT_EQ(still.map_scan.ranges, r.map_scan.ranges);
  ASSERT_EQ(still.invisible_humans.size(), 1u);
}

TEST(PerceptionTest, SameSeedSameResult) {
  const sim::DistanceField field(corridor());
  PerceptionConfig config;
  config.lidar.range_noise_stddev = 0.02;
  config.lidar.dropout_probability = 0.1;
  config.tracker.position_noise_stddev = 0.05;
  const std::vector<HumanCircle> humans{{Vec2(6.0, 1.0), 0.3, 0}};
  auto run = [&](std::uint64_t seed) {
    Perception perception(config, field);
    sim::Rng rng(seed);
    PerceptionResult r;
    for (int k = 0; k < 5; ++k) r = perception.update(0.1 * k, Pose2{1.0, 1.0, 0.0}, humans, rng);
    return r;
  };
  const PerceptionResult a = run(8);
  const PerceptionResult b = run(8);
  const PerceptionResult c = run(9);
  EXPECT_EQ(a.full_scan.ranges, b.full_scan.ranges);
  ASSERT_EQ(a.humans.size(), 1u);
  ASSERT_EQ(b.humans.size(), 1u);
  EXPECT_EQ(a.humans[0].position, b.humans[0].position);
  EXPECT_EQ(a.humans[0].velocity, b.humans[0].velocity);
  EXPECT_NE(a.full_scan.ranges, c.full_scan.ranges);
}

TEST(PerceptionTest, InvisibleHumansCanBeSwitchedOff) {
  const sim::DistanceField field(corridor());
  PerceptionConfig config;
  config.enable_invisible = false;
  Perception perception(config, field);
  sim::Rng rng(1);
  const PerceptionResult r = perception.update(0.0, Pose2{1.0, 1.0, 0.0}, {}, rng);
  // The detectors' laser is not cast either; the full scan and its draws are
  // those of a run with the detectors on (same seed, same pose).
  EXPECT_TRUE(r.map_scan.ranges.empty());
  Perception detecting(PerceptionConfig{}, field);
  sim::Rng same(1);
  const PerceptionResult d = detecting.update(0.0, Pose2{1.0, 1.0, 0.0}, {}, same);
  EXPECT_EQ(d.map_scan.ranges.size(), 1081u);
  EXPECT_EQ(r.full_scan.ranges, d.full_scan.ranges);
  EXPECT_EQ(rng.uniform(), same.uniform());
  EXPECT_TRUE(r.corners.empty());
  EXPECT_TRUE(r.invisible_humans.empty());
  EXPECT_EQ(r.passage.kind, PassageKind::None);
}

TEST(PerceptionTest, RefusesAConfigNamingTheBlock) {
  const sim::DistanceField field(corridor());
  auto refused = [&](const PerceptionConfig& config) -> std::string {
    try {
      const Perception perception(config, field);
    } catch (const sim::ConfigError& e) {
      return e.field();
    }
    return "";
  };
  EXPECT_EQ(refused(PerceptionConfig{}), "");
  PerceptionConfig config;
  config.map_scan.rays = 0;
  EXPECT_EQ(refused(config), "map_scan.rays");
  config = PerceptionConfig{};
  config.lidar.range_max = -1.0;
  EXPECT_EQ(refused(config), "lidar.range_max");
  config = PerceptionConfig{};
  config.passage.max_side = 0.5;  // below min_side
  EXPECT_EQ(refused(config), "passages.min_side");
  config = PerceptionConfig{};
  config.invisible.gap_threshold = 0.0;
  EXPECT_EQ(refused(config), "invisible_humans.gap_threshold");
}

}  // namespace
}  // namespace lookout::perception
