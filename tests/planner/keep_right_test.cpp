// Keeping to the right (planner/band/keep_right.hpp) in corridors whose
// walls' distances can be counted on paper.

#include "lookout/planner/band/keep_right.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace lookout::planner {
namespace {

// A 4 x 2 m corridor of 5 cm cells along x: its bottom two rows (y < 0.1)
// and top two rows (y >= 1.9) are wall. A point's clearance is y - 0.1 from
// the bottom wall's face, 1.9 - y from the top one's.
sim::DistanceField corridor() {
  sim::OccupancyGrid grid(80, 40, 0.05, Vec2(0.0, 0.0));
  for (int x = 0; x < 80; ++x) {
    for (int y : {0, 1, 38, 39}) grid.set(x, y, sim::Cell::Occupied);
  }
  return sim::DistanceField(grid);
}

KeepRightConfig config(double shift) {
  KeepRightConfig c;
  c.shift = shift;
  c.ramp = 0.6;
  c.wall_margin = 0.1;
  return c;
}

TEST(KeepRight, RampsToTheFullMoveWhereTheCorridorLeavesRoom) {
  // Along +x the right is -y. Points every 0.1 m from x = 1; the move grows
  // by 0.05 m per 0.1 m of path (0.3 m over the 0.6 m ramp) and stays 0.3
  // from the 7th point on. The robot needs 0.3 + 0.1 = 0.4 m from the wall:
  // y = 0.7 has 0.6, room for 0.2 m more, so the full move is made.
  const sim::DistanceField field = corridor();
  const std::vector<Vec2> path = {{1.0, 1.0}, {3.0, 1.0}};
  const std::vector<Vec2> moved = keptRight(path, field, 0.3, false, config(0.3));
  ASSERT_EQ(moved.size(), 21u);
  for (int i = 0; i < 21; ++i) {
    EXPECT_NEAR(moved[i].x(), 1.0 + 0.1 * i, 1e-9) << i;
    EXPECT_NEAR(moved[i].y(), 1.0 - 0.05 * std::min(i, 6), 1e-9) << i;
  }
}

TEST(KeepRight, AtThePathsEndTheMoveRampsBackToTheGoal) {
  // keep_end: the last point (x = 3) stays; the points before it move at
  // most one step more than the next: 1, 2, ... 6 steps back from the end.
  const sim::DistanceField field = corridor();
  const std::vector<Vec2> moved = keptRight({{1.0, 1.0}, {3.0, 1.0}}, field, 0.3, true, config(0.3));
  ASSERT_EQ(moved.size(), 21u);
  EXPECT_NEAR(moved[20].y(), 1.0, 1e-9);
  EXPECT_NEAR(moved[19].y(), 0.95, 1e-9);
  EXPECT_NEAR(moved[15].y(), 0.75, 1e-9);
  EXPECT_NEAR(moved[14].y(), 0.70, 1e-9);
  EXPECT_NEAR(moved[10].y(), 0.70, 1e-9);
}

TEST(KeepRight, TheWallLimitsTheMove) {
  // On y = 0.62 the clearance is 0.52: 0.1 m of room above the 0.42 needed
  // would be 0.12, so two 0.05 m steps (0.42 left) and not a third (0.37).
  const sim::DistanceField field = corridor();
  const std::vector<Vec2> moved = keptRight({{1.0, 0.62}, {3.0, 0.62}}, field, 0.3, false, config(0.3));
  ASSERT_EQ(moved.size(), 21u);
  EXPECT_NEAR(moved[1].y(), 0.57, 1e-9);
  for (int i = 2; i < 21; ++i) EXPECT_NEAR(moved[i].y(), 0.52, 1e-9) << i;
}

TEST(KeepRight, NoMoveWhenOff) {
  const sim::DistanceField field = corridor();
  const std::vector<Vec2> path = {{1.0, 1.0}, {3.0, 1.0}};
  EXPECT_EQ(keptRight(path, field, 0.3, false, config(0.0)), path);
}

}  // namespace
}  // namespace lookout::planner
