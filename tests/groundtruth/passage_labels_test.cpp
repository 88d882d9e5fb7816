// The passage ahead on hand-made maps (groundtruth_maps.hpp), the robot at
// (1, 5) facing +x.

#include <gtest/gtest.h>

#include "lookout/groundtruth/passage_labels.hpp"
#include "groundtruth_maps.hpp"

namespace lookout::groundtruth {
namespace {

using testing::addBox;
using testing::openGrid;

PassageTruth passageAt(const sim::OccupancyGrid& grid, const sim::Pose2& robot = {1.0, 5.0, 0.0}) {
  const sim::DistanceField field(grid);
  return passageAhead(field, sweepView(grid, robot, SensorView{}));
}

// A wall x in [3, 3.2] across the whole map with a 1 m door, y in [4.5, 5.5].
// The rays past a jamb's front edge graze its door face (they slope away
// from the centre line), so the occluding edges are the back ones, (3.2, 4.5)
// and (3.2, 5.5) (to within a ray step: the last ray on the door face ends
// 2 cm short of the back edge). The lower hides space counter-clockwise of
// it (the door), the upper clockwise: 1 m apart, and the wall goes on past
// both ends along the line between them. The jambs are
// sqrt(2.2^2 + 0.5^2) = 2.256 m away.
TEST(PassageAhead, DoorBetweenTwoJambs) {
  sim::OccupancyGrid grid = openGrid();
  addBox(grid, 3.0, 0.0, 3.2, 4.5);
  addBox(grid, 3.0, 5.5, 3.2, 10.0);
  const PassageTruth p = passageAt(grid);
  EXPECT_EQ(p.kind, PassageKind::Door);
  EXPECT_NEAR((p.a - p.b).norm(), 1.0, 0.01);
  EXPECT_NEAR(p.distance, 2.256, 0.03);
}

// The same wall 4 m ahead (x in [5, 5.2]): the jambs are 4.03 m away, past 3 m.
TEST(PassageAhead, DoorBeyondThreeMetresIsNone) {
  sim::OccupancyGrid grid = openGrid();
  addBox(grid, 5.0, 0.0, 5.2, 4.5);
  addBox(grid, 5.0, 5.5, 5.2, 10.0);
  EXPECT_EQ(passageAt(grid).kind, PassageKind::None);
}

// A 0.4 m square pillar centred (3.2, 5): its front corners (3, 4.8) and
// (3, 5.2), 2.01 m away, each hide space on their outer side.
TEST(PassageAhead, IsolatedSquareIsAPillar) {
  sim::OccupancyGrid grid = openGrid();
  addBox(grid, 3.0, 4.8, 3.4, 5.2);
  const PassageTruth p = passageAt(grid);
  EXPECT_EQ(p.kind, PassageKind::Pillar);
  EXPECT_NEAR(p.distance, 2.01, 0.01);
}

// A 3 m wide wall block (x in [3, 3.4], y in [3.5, 6.5]) is not isolated
// within 2 m: no pillar. Its corners (3, 3.5) and (3, 6.5), 2.5 m away, are
// 3 m apart (past a door's 2 m) and lone wall ends, but the cast across from
// each (down from the upper one, just in front of the face x = 3) runs
// through the open room to the map's edge, 6.5 m: no wall passage either.
TEST(PassageAhead, WideBlockIsNotAPillar) {
  sim::OccupancyGrid grid = openGrid();
  addBox(grid, 3.0, 3.5, 3.4, 6.5);
  EXPECT_EQ(passageAt(grid).kind, PassageKind::None);
}

// A corridor y in [4, 6]: the right wall (y in [3.8, 4]) runs on, the left
// (y in [6, 6.2]) ends at x = 3. Its corner (3, 6), 2.24 m away, hides the
// side opening; across from it, straight down, the right wall at y = 4:
// 2 m, in [0.7, 3]: a wall passage.
TEST(PassageAhead, OpeningOnOneSideWallOnTheOther) {
  sim::OccupancyGrid grid = openGrid();
  addBox(grid, 0.0, 3.8, 10.0, 4.0);
  addBox(grid, 0.0, 6.0, 3.0, 6.2);
  const PassageTruth p = passageAt(grid);
  EXPECT_EQ(p.kind, PassageKind::Wall);
  EXPECT_NEAR(p.a.x(), 3.0, 0.01);
  EXPECT_NEAR(p.a.y(), 6.0, 0.01);
  EXPECT_NEAR(p.b.y(), 4.0, 0.03);
}

// The end of a 1.4 m corridor the robot is in (one-cell walls, y in
// [4.25, 4.3] and [5.7, 5.75], x up to 3), opening into the room: the paper's
// "openings and endings of the corridors", a door. The rays past each wall's
// end go on into the room, so both ends occlude: (3, 4.3) hiding space
// counter-clockwise, (3, 5.7) clockwise, 1.4 m apart, sqrt(2^2 + 0.7^2) =
// 2.119 m away. The walls do not go on along the line between the ends (the
// point 0.25 m past (3, 4.3) on it, (3, 4.05), is 0.2 m from the wall's
// lower face y = 4.25, more than 0.15): until this case was added the
// referee read this as a wall passage. They run back towards the robot square to
// it: (2.75, 4.3) is on the wall, so it is a door.
TEST(PassageAhead, EndOfTheCorridorTheRobotIsInIsADoor) {
  sim::OccupancyGrid grid = openGrid();
  addBox(grid, 0.0, 4.25, 3.0, 4.3);
  addBox(grid, 0.0, 5.7, 3.0, 5.75);
  const PassageTruth p = passageAt(grid);
  EXPECT_EQ(p.kind, PassageKind::Door);
  EXPECT_NEAR((p.a - p.b).norm(), 1.4, 0.02);
  EXPECT_NEAR(p.distance, 2.119, 0.02);
}

TEST(PassageAhead, OpenRoomAndPlainCorridorHaveNone) {
  EXPECT_EQ(passageAt(openGrid(), {5.0, 5.0, 0.0}).kind, PassageKind::None);
  sim::OccupancyGrid corridor = openGrid();
  addBox(corridor, 0.0, 3.8, 10.0, 4.0);
  addBox(corridor, 0.0, 6.0, 10.0, 6.2);
  EXPECT_EQ(passageAt(corridor).kind, PassageKind::None);
}

}  // namespace
}  // namespace lookout::groundtruth
