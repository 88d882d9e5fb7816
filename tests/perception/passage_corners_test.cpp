// The `corners` passage rule on hand-built worlds of 0.1 m cells, one per
// miss of the paper's rule that issue 12 lists: a corridor's end, a door
// seen off its axis (the paper's rule pairs no jambs), a small square
// pillar, a textbook wall passage, and nothing ahead. The map scan: 1081
// rays from -135 deg, ray k at -135 + 0.25 k deg, 7 m.

#include "lookout/perception/passage_corners.hpp"

#include <gtest/gtest.h>

#include "lookout/perception/invisible_humans.hpp"
#include "lookout/perception/lidar.hpp"
#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

PassageConfig rule(PassageRule r) {
  PassageConfig c;
  c.rule = r;
  return c;
}

PerceptionResult perceive(const sim::OccupancyGrid& grid, const Pose2& robot, const PassageConfig& config) {
  const sim::DistanceField field(grid);
  PerceptionResult result;
  result.map_scan = Lidar(mapScanConfig()).mapScan(GridRayCaster(grid), robot);
  InvisibleHumanConfig paper_placement;  // the humans' positions below are the gap line's
  paper_placement.placement = Placement::GapLine;
  InvisibleHumanDetector(paper_placement).detect(result.map_scan, field, result);
  result.passage = PassageDetector(config).detect(result, field);
  return result;
}

TEST(CornerPassages, EndOfTheCorridorIsADoor) {
  // A 1.4 m corridor, walls y in [2.2, 2.3] and [3.7, 3.8] up to x = 4, in a
  // 10 x 6 m room; the robot in it at (2, 3) facing +x. Ray 618 (19.5 deg)
  // meets the upper wall's face y = 3.7 at x = 2 + 0.7 / tan 19.5 = 3.97674;
  // ray 617 (19.25 deg) reaches y = 3.7 at x = 4.0045, past the wall's end,
  // and runs on to 7 m: a corner (3.97674, 3.7) hiding space clockwise. The
  // lower wall is its mirror image, (3.97674, 2.3) hiding space
  // counter-clockwise: 1.4 m apart, 2.097 m away, within 3 m and 60 deg.
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 0.0, 2.2, 4.0, 2.3);
  test_worlds::fillRect(grid, 0.0, 3.7, 4.0, 3.8);
  const PerceptionResult r = perceive(grid, Pose2{2.0, 3.0, 0.0}, rule(PassageRule::Corners));
  EXPECT_EQ(r.passage.kind, PassageKind::Door);
  EXPECT_NEAR(r.passage.base_a.x(), 3.976739, 1e-5);
  EXPECT_NEAR(r.passage.base_a.y(), 2.3, 1e-9);
  EXPECT_NEAR(r.passage.base_b.y(), 3.7, 1e-9);
  EXPECT_NEAR(r.passage.width, 1.4, 1e-9);

  // The walls run back towards the robot, not on along the door's line: the
  // point 0.25 m on from (3.977, 2.3) along it, (3.977, 2.05), is 0.15 m from
  // the wall's lower face. With jamb_in_line 0.1 that point fails; the point
  // 0.25 m back towards the robot, (3.727, 2.3), lies on the wall's face:
  // still a door.
  PassageConfig tight = rule(PassageRule::Corners);
  tight.jamb_in_line = 0.1;
  EXPECT_EQ(perceive(grid, Pose2{2.0, 3.0, 0.0}, tight).passage.kind, PassageKind::Door);
}

TEST(CornerPassages, DoorSeenOffItsAxisIsADoor) {
  // A 1 m door y in [2.5, 3.5] in a wall x in [3.0, 3.1]; the robot off its
  // axis at (2, 2.85). Lower jamb: ray 469 (-17.75 deg) meets its top face
  // y = 2.5 at x = 2 + 0.35 / tan 17.75 = 3.09340; ray 470 (-17.5 deg) is at
  // y = 2.5032 at x = 3.1, past the jamb: a corner hiding space
  // counter-clockwise, 1.1481 m away. Upper jamb: ray 663 (30.75 deg) meets
  // y = 3.5 at x = 2 + 0.65 / tan 30.75 = 3.09255; ray 662 (30.5 deg) reaches
  // y = 3.5 at x = 3.1031, past it: hiding space clockwise, 1.2713 m away.
  // 1.0000 m apart, the wall on past both ends: a door. The paper's triangle
  // needs the two humans' distances within 0.1 m of each other; off the
  // axis they are not, so the paper's rule pairs no jambs (the issue's "door
  // with one jamb found") and finds no door here.
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 3.0, 0.0, 3.1, 2.5);
  test_worlds::fillRect(grid, 3.0, 3.5, 3.1, 6.0);
  const Pose2 robot{2.0, 2.85, 0.0};
  const PerceptionResult r = perceive(grid, robot, rule(PassageRule::Corners));
  EXPECT_EQ(r.passage.kind, PassageKind::Door);
  EXPECT_NEAR(r.passage.base_a.x(), 3.093400, 1e-5);
  EXPECT_NEAR(r.passage.base_b.x(), 3.092552, 1e-5);
  EXPECT_NEAR(r.passage.width, 1.0, 1e-5);
  const PerceptionResult paper = perceive(grid, robot, rule(PassageRule::Paper));
  ASSERT_EQ(paper.invisible_humans.size(), 2u);
  const double side_a = (paper.invisible_humans[0].position - robot.position()).norm();
  const double side_b = (paper.invisible_humans[1].position - robot.position()).norm();
  EXPECT_GT(std::abs(side_a - side_b), 0.1);
  EXPECT_NE(paper.passage.kind, PassageKind::Door);
}

TEST(CornerPassages, SmallSquarePillarIsAPillar) {
  // A 0.3 m square pillar [3.0, 3.3] x [2.9, 3.2]; the robot at (2, 3.05).
  // Ray 574 (8.5 deg) meets its front face x = 3 at y = 3.05 + tan 8.5 =
  // 3.199451; ray 575 (8.75 deg) passes above it (y = 3.2039 at x = 3) to
  // 7 m: a corner hiding space counter-clockwise. Ray 506 (-8.5 deg) meets
  // the face at y = 2.900549, ray 505 passes below: hiding space clockwise.
  // Clockwise-hiding first, then counter-clockwise, 0.298902 m apart, 1.011 m
  // away, on one obstacle of 3 x 3 cells: a pillar. The paper's triangle
  // needs its base (the two humans behind) at least 1.6 m; they are nearer.
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 3.0, 2.9, 3.3, 3.2);
  const Pose2 robot{2.0, 3.05, 0.0};
  const PerceptionResult r = perceive(grid, robot, rule(PassageRule::Corners));
  EXPECT_EQ(r.passage.kind, PassageKind::Pillar);
  EXPECT_NEAR(r.passage.base_a.y(), 2.900549, 1e-5);
  EXPECT_NEAR(r.passage.base_b.y(), 3.199451, 1e-5);
  EXPECT_NEAR(r.passage.width, 0.298902, 1e-5);
  const PerceptionResult paper = perceive(grid, robot, rule(PassageRule::Paper));
  ASSERT_EQ(paper.invisible_humans.size(), 2u);
  EXPECT_EQ(r.passage.humans.size(), 2u);  // the humans of both corners
  EXPECT_LT((paper.invisible_humans[0].position - paper.invisible_humans[1].position).norm(), 1.6);
  EXPECT_NE(paper.passage.kind, PassageKind::Pillar);
}

TEST(CornerPassages, OpeningOnOneSideWallOnTheOtherIsAWallPassage) {
  // The corridor y in [0.1, 2] of the paper-rule test with its 1 m side
  // opening x in [4, 5]; the robot at (1.5, 1). Ray 628 (22 deg) meets the
  // upper wall's underside y = 2 at x = 1.5 + 1 / tan 22 = 3.9751; ray 627
  // (21.75 deg) reaches y = 2 at x = 4.0065, in the opening, and ends on the
  // far side's face x = 5 at y = 2.396: a corner hiding space clockwise,
  // 2.669 m away. The opening's far end (5, 2) does not occlude (the face
  // x = 5 and the wall's underside meet there), so no door; the block is not
  // small, so no pillar. Across, from (3.9751, 2) + 0.05 ((0, -1) - (1, 0)) =
  // (3.9251, 1.95) straight down: the corridor's lower wall y = 0.1, 1.85 m
  // away, in [0.7, 3]: a wall passage.
  sim::OccupancyGrid grid = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(grid, 0.0, 2.0, 4.0, 6.0);
  test_worlds::fillRect(grid, 5.0, 2.0, 10.0, 6.0);
  const PerceptionResult r = perceive(grid, Pose2{1.5, 1.0, 0.0}, rule(PassageRule::Corners));
  EXPECT_EQ(r.passage.kind, PassageKind::Wall);
  EXPECT_NEAR(r.passage.base_a.x(), 3.975087, 1e-5);
  EXPECT_NEAR(r.passage.base_a.y(), 2.0, 1e-9);
  EXPECT_NEAR(r.passage.base_b.x(), 3.925087, 1e-5);
  EXPECT_NEAR(r.passage.base_b.y(), 0.1, 0.005);  // sphere tracing stops within 5 mm
}

TEST(CornerPassages, NothingAheadIsNone) {
  // An empty room: the walls are seen without a gap, no corner. A straight
  // corridor 1.4 m wide running the room's length: its faces are seen
  // without a gap either (consecutive end points along a face at 5 m are
  // 5 * 0.0044 / sin(8 deg) = 0.16 m apart, under the 0.5 m gap).
  EXPECT_EQ(perceive(test_worlds::walledGrid(6.0, 6.0), Pose2{3.0, 3.0, 0.0}, rule(PassageRule::Corners)).passage.kind,
            PassageKind::None);
  sim::OccupancyGrid corridor = test_worlds::walledGrid(10.0, 6.0);
  test_worlds::fillRect(corridor, 0.0, 2.2, 10.0, 2.3);
  test_worlds::fillRect(corridor, 0.0, 3.7, 10.0, 3.8);
  const PerceptionResult r = perceive(corridor, Pose2{2.0, 3.0, 0.0}, rule(PassageRule::Corners));
  EXPECT_TRUE(r.corners.empty());
  EXPECT_EQ(r.passage.kind, PassageKind::None);
}

}  // namespace
}  // namespace lookout::perception
