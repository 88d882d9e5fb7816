// Passages (paper section III-B): a doorway, a pillar and a one-sided opening
// built on the grid, and the limits of each test on hand-made inputs.

#include "lookout/perception/passages.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/perception/invisible_humans.hpp"
#include "lookout/perception/lidar.hpp"
#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

using sim::Vec2;

PerceptionResult perceive(const sim::OccupancyGrid& grid, const Pose2& robot, const PassageConfig& config = {}) {
  const sim::DistanceField field(grid);
  PerceptionResult result;
  result.map_scan = Lidar(mapScanConfig()).mapScan(GridRayCaster(grid), robot);
  InvisibleHumanDetector().detect(result.map_scan, field, result);
  result.passage = PassageDetector(config).detect(result, field);
  return result;
}

TEST(PassagesTest, DoorwayStraightAheadGivesTwoHumansAndADoor) {
  // A one-cell wall x in [3.0, 3.1] with a 1 m door y in [2.5, 3.5]; robot at
  // (2, 3) facing it. Upper jamb: its far corner (3.1, 3.5) is at
  // atan(0.5 / 1.1) = 24.44 deg; ray 638 (24.5 deg) meets the jamb's lower
  // face y = 3.5 at x = 2 + 0.5 / tan 24.5 = 3.097150 (V1), ray 637 (24.25 deg)
  // passes the door to the room's far wall. Hidden side: left, n = (-0.410, 0.912)
  // along u = (0.912, 0.410); H = V1 + s u + 0.45 n:
  //   s = 0.4: (3.2776, 4.0744), 0.178 from the wall's back face x = 3.1 -> on
  //   s = 0.6: (3.4600, 4.1564), 0.360 from it; bearing 38.4 deg, the ray
  //            there meets the wall face x = 3 at 1.28 m < 1.86 m: hidden.
  // The lower jamb is the mirror image: (3.4600, 1.8436). Triangle with the
  // robot: sides 1.862469 and 1.862469 (equal), base 2.312790 (in [1.6, 3]),
  // sides in [0.8, 2]. Centre ray: through the door to the far wall, 7 m
  // (range max) > bisector 1.46: a door.
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 3.0, 0.0, 3.1, 2.5);
  test_worlds::fillRect(grid, 3.0, 3.5, 3.1, 6.0);
  const PerceptionResult r = perceive(grid, Pose2{2.0, 3.0, 0.0});
  ASSERT_EQ(r.invisible_humans.size(), 2u);
  EXPECT_NEAR(r.invisible_humans[0].position.x(), 3.459980, 1e-6);
  EXPECT_NEAR(r.invisible_humans[0].position.y(), 1.843605, 1e-6);
  EXPECT_NEAR(r.invisible_humans[1].position.x(), 3.459980, 1e-6);
  EXPECT_NEAR(r.invisible_humans[1].position.y(), 4.156395, 1e-6);
  EXPECT_EQ(r.passage.kind, PassageKind::Door);
  EXPECT_NEAR(r.passage.width, 2.312790, 1e-6);
  EXPECT_NEAR(r.passage.apex.x(), 2.0, 1e-12);
  EXPECT_NEAR(r.passage.apex.y(), 3.0, 1e-12);
  EXPECT_EQ(r.passage.humans.size(), 2u);
}

TEST(PassagesTest, PillarAheadGivesAPillar) {
  // A 0.4 x 1.6 m pillar [2.5, 2.9] x [2.2, 3.8] in a 10 x 6 m room; robot at
  // (1.8, 3) facing it. Its front corners give V1 on the front face near
  // (2.5, 2.2) and (2.5, 3.8) (rays at -48.75 and 48.75 deg), V2 on the room's
  // walls behind. Walking H along V1V2 with the offset towards the pillar's
  // shadow: at s = 0.6, H = (3.2330, 2.0430), 0.368 from the corner (2.9, 2.2)
  // and hidden behind the pillar; the other the mirror image (3.2330, 3.9570).
  // Sides 1.723179 each, base 1.914035, both within the limits. The centre ray
  // meets the pillar's front at 2.5 - 1.8 = 0.7 m, short of the bisector
  // 3.2330 - 1.8 = 1.433: a pillar.
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 2.5, 2.2, 2.9, 3.8);
  const PerceptionResult r = perceive(grid, Pose2{1.8, 3.0, 0.0});
  ASSERT_EQ(r.invisible_humans.size(), 2u);
  EXPECT_NEAR(r.invisible_humans[0].position.x(), 3.232991, 1e-6);
  EXPECT_NEAR(r.invisible_humans[0].position.y(), 2.042983, 1e-6);
  EXPECT_NEAR(r.invisible_humans[1].position.y(), 3.957017, 1e-6);
  EXPECT_NEAR(r.map_scan.ranges[540], 0.7, 1e-9);
  EXPECT_EQ(r.passage.kind, PassageKind::Pillar);
  EXPECT_NEAR(r.passage.width, 1.914035, 1e-6);
}

TEST(PassagesTest, OpeningOnOneSideWithAWallOnTheOtherIsAWallPassage) {
  // The side opening of invisible_humans_test: one human at (4.425523,
  // 2.609649), 3.784862 m from the robot at (1, 1), from the corner ray at
  // +18.5 deg. The mirrored ray (-18.5 deg, ray 466) meets the corridor's
  // lower wall y = 0.1 at range 0.9 / sin 18.5 = 2.836391, point
  // (1 + 0.9 / tan 18.5, 0.1) = (3.689816, 0.1). 3.784862 - 2.836391 = 0.948
  // < 1 m: a wall passage, 2.615264 m wide (human to wall point).
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 0.0, 2.0, 4.0, 6.0);
  test_worlds::fillRect(grid, 5.0, 2.0, 10.0, 6.0);
  const PerceptionResult r = perceive(grid, Pose2{1.0, 1.0, 0.0});
  ASSERT_EQ(r.invisible_humans.size(), 1u);
  EXPECT_EQ(r.passage.kind, PassageKind::Wall);
  EXPECT_NEAR(r.passage.base_b.x(), 3.689816, 1e-6);
  EXPECT_NEAR(r.passage.base_b.y(), 0.1, 1e-9);
  EXPECT_NEAR(r.passage.width, 2.615264, 1e-6);
  EXPECT_EQ(r.passage.humans, std::vector<int>{0});

  // With a limit on the human's distance below its 3.78 m, no passage.
  PassageConfig near_only;
  near_only.wall_max_distance = 2.0;
  EXPECT_EQ(perceive(grid, Pose2{1.0, 1.0, 0.0}, near_only).passage.kind, PassageKind::None);
}

TEST(PassagesTest, OpenRoomGivesNone) {
  const PerceptionResult r = perceive(test_worlds::walledGrid(6.0, 6.0), Pose2{3.0, 3.0, 0.0});
  EXPECT_EQ(r.passage.kind, PassageKind::None);
  EXPECT_STREQ(passageName(r.passage.kind), "none");
}

// The paper's tests read no map.
const sim::DistanceField kNoMap;

// A hand-made result: robot at the origin facing +x, 1081-ray map scan
// reading `far` everywhere, invisible humans at the given points, each from a
// corner on the ray towards it.
PerceptionResult handMade(const std::vector<Vec2>& humans, double far = 7.0) {
  PerceptionResult r;
  r.map_scan.angle_min = -135.0 * sim::kPi / 180.0;
  r.map_scan.angle_increment = 0.25 * sim::kPi / 180.0;
  r.map_scan.range_max = 7.0;
  r.map_scan.ranges.assign(1081, far);
  for (const Vec2& p : humans) {
    const int ray = nearestRay(r.map_scan, std::atan2(p.y(), p.x()));
    r.corners.push_back(CornerPair{0.8 * p, 1.2 * p, ray, ray - 1});
    InvisibleHuman h;
    h.position = p;
    h.corner = static_cast<int>(r.corners.size()) - 1;
    r.invisible_humans.push_back(h);
  }
  return r;
}

TEST(PassagesTest, TriangleLimitsFollowThePaper) {
  // Humans at (1.5, +-1): sides sqrt(1.5^2 + 1) = 1.802776, base 2, bisector
  // 1.5. Centre ray 7 m: door; 1.0 m: pillar; 1.4 m: pillar by the paper
  // (1.4 < 1.5) but a door by the code's rule (1.4 > 1.33).
  const PassageDetector paper;
  EXPECT_EQ(paper.detect(handMade({{1.5, 1.0}, {1.5, -1.0}}), kNoMap).kind, PassageKind::Door);
  PerceptionResult short_centre = handMade({{1.5, 1.0}, {1.5, -1.0}});
  short_centre.map_scan.ranges[540] = 1.0;
  EXPECT_EQ(paper.detect(short_centre, kNoMap).kind, PassageKind::Pillar);
  short_centre.map_scan.ranges[540] = 1.4;
  EXPECT_EQ(paper.detect(short_centre, kNoMap).kind, PassageKind::Pillar);
  PassageConfig code;
  code.code_door_test = true;
  EXPECT_EQ(PassageDetector(code).detect(short_centre, kNoMap).kind, PassageKind::Door);

  // Base 1.5 m (humans at +-0.75) is below 1.6: none; the code has no lower limit.
  EXPECT_EQ(paper.detect(handMade({{1.5, 0.75}, {1.5, -0.75}}), kNoMap).kind, PassageKind::None);
  PassageConfig no_min_base;
  no_min_base.min_base = 0.0;
  EXPECT_EQ(PassageDetector(no_min_base).detect(handMade({{1.5, 0.75}, {1.5, -0.75}}), kNoMap).kind, PassageKind::Door);

  // Sides 1.802776 and sqrt(1.65^2 + 1) = 1.929378 differ by 0.127 > 0.1: none.
  EXPECT_EQ(paper.detect(handMade({{1.5, 1.0}, {1.65, -1.0}}), kNoMap).kind, PassageKind::None);
  // Sides sqrt(2.5^2 + 1) = 2.69 > 2: none.
  EXPECT_EQ(paper.detect(handMade({{2.5, 1.0}, {2.5, -1.0}}), kNoMap).kind, PassageKind::None);
  // Only the two nearest count: a third human farther away changes nothing.
  const Passage with_third = paper.detect(handMade({{4.0, 0.5}, {1.5, 1.0}, {1.5, -1.0}}), kNoMap);
  EXPECT_EQ(with_third.kind, PassageKind::Door);
  EXPECT_EQ(with_third.humans, (std::vector<int>{1, 2}));
}

TEST(PassagesTest, WallPassageNeedsAWallAtAboutTheHumansDistance) {
  // One human at (1, 1), sqrt 2 = 1.414214 m away, its corner on the ray at
  // +45 deg (ray 720); the mirrored ray is -45 deg (ray 360).
  PerceptionResult r = handMade({{1.0, 1.0}});
  EXPECT_EQ(r.corners[0].ray, 720);
  r.map_scan.ranges[360] = 1.2;  // |1.2 - 1.414| = 0.21 < 1: a wall passage
  Passage p = PassageDetector().detect(r, kNoMap);
  EXPECT_EQ(p.kind, PassageKind::Wall);
  EXPECT_NEAR(p.base_b.x(), 1.2 * std::cos(sim::kPi / 4), 1e-9);
  EXPECT_NEAR(p.base_b.y(), -1.2 * std::sin(sim::kPi / 4), 1e-9);
  r.map_scan.ranges[360] = 2.5;  // 1.09 apart: none
  EXPECT_EQ(PassageDetector().detect(r, kNoMap).kind, PassageKind::None);
  r.map_scan.ranges[360] = 7.0;  // no wall at all (range max): none
  EXPECT_EQ(PassageDetector().detect(r, kNoMap).kind, PassageKind::None);
}

TEST(PassagesTest, RejectsConfigsItCannotUse) {
  auto refused = [](const PassageConfig& config) { return test_worlds::refusedField<PassageDetector>(config); };
  EXPECT_EQ(refused(PassageConfig{}), "");  // wall_max_distance infinity: no limit
  PassageConfig config;
  config.min_base = 4.0;  // above max_base
  EXPECT_EQ(refused(config), "passages.min_base");
  config = PassageConfig{};
  config.min_side = 2.5;  // above max_side
  EXPECT_EQ(refused(config), "passages.min_side");
  config = PassageConfig{};
  config.wall_max_distance = 0.0;  // would rule out every wall passage: switch them off another way
  EXPECT_EQ(refused(config), "passages.wall_max_distance");
  config = PassageConfig{};
  config.side_tolerance = std::nan("");
  EXPECT_EQ(refused(config), "passages.side_tolerance");
  config = PassageConfig{};
  config.code_door_test = true;
  config.door_centre_range = 0.0;  // every centre ray that reaches past the sensor means a door
  EXPECT_EQ(refused(config), "");
  try {
    config = PassageConfig{};
    config.min_base = 4.0;
    PassageDetector detector(config);
    FAIL() << "no error";
  } catch (const sim::ConfigError& e) {
    EXPECT_EQ(e.rule(), "must not exceed max_base");
    EXPECT_STREQ(e.what(), "passages.min_base: must not exceed max_base");
  }
}

}  // namespace
}  // namespace lookout::perception
