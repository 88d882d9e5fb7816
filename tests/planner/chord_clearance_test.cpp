// chordKeepsClearance on a grid whose wall distances are known by hand.

#include "lookout/planner/chord_clearance.hpp"

#include <gtest/gtest.h>

#include "planner_test_maps.hpp"

namespace lookout::planner {
namespace {

using sim::Vec2;
using testing::freeGrid;
using testing::occupy;

// 0.1 m cells, 40 x 40 (4 m square); one wall of cells cx = 20..39, cy = 20
// (the square x in [2, 4], y in [2, 2.1]). A point (x, y) with x >= 2 and
// y < 2 is 2 - y from it; the outer edge of the grid is free.
class ChordClearanceTest : public ::testing::Test {
 protected:
  ChordClearanceTest() : grid_(freeGrid(40, 40, 0.1)) {
    occupy(grid_, 20, 20, 39, 20);
    field_ = sim::DistanceField(grid_);
  }
  sim::OccupancyGrid grid_;
  sim::DistanceField field_;
};

TEST_F(ChordClearanceTest, AChordAlongTheWallKeepsItsDistance) {
  // y = 1.5 from x = 2.2 to 3.8: 0.5 m from the wall all along.
  EXPECT_TRUE(chordKeepsClearance(field_, Vec2(2.2, 1.5), Vec2(3.8, 1.5), 0.49));
  EXPECT_FALSE(chordKeepsClearance(field_, Vec2(2.2, 1.5), Vec2(3.8, 1.5), 0.51));
}

TEST_F(ChordClearanceTest, OnlyTheChordsNearestSampleDecides) {
  // From (3, 0.5) up to (3, 1.7): the last point is 0.3 m from the wall, the
  // first 1.5 m; the chord is clear of 0.29 m, not of 0.31 m.
  EXPECT_TRUE(chordKeepsClearance(field_, Vec2(3.0, 0.5), Vec2(3.0, 1.7), 0.29));
  EXPECT_FALSE(chordKeepsClearance(field_, Vec2(3.0, 0.5), Vec2(3.0, 1.7), 0.31));
  // The same chord backwards gives the same answers.
  EXPECT_FALSE(chordKeepsClearance(field_, Vec2(3.0, 1.7), Vec2(3.0, 0.5), 0.31));
}

TEST_F(ChordClearanceTest, ANarrowWallBetweenTheEndsIsNotMissed) {
  // From (3, 1.5) to (3, 2.6): both ends 0.5 m from the wall, the chord goes
  // through it (clearance 0 at y = 2..2.1; samples every 2.5 cm land in it).
  EXPECT_TRUE(field_.clearance(Vec2(3.0, 1.5)) > 0.49 && field_.clearance(Vec2(3.0, 2.6)) > 0.49);
  EXPECT_FALSE(chordKeepsClearance(field_, Vec2(3.0, 1.5), Vec2(3.0, 2.6), 0.01));
}

TEST_F(ChordClearanceTest, AChordOfNoLengthIsItsPoint) {
  // (1, 1): the wall's corner (2, 2) is sqrt(2) = 1.414 m away.
  EXPECT_TRUE(chordKeepsClearance(field_, Vec2(1.0, 1.0), Vec2(1.0, 1.0), 1.41));
  EXPECT_FALSE(chordKeepsClearance(field_, Vec2(1.0, 1.0), Vec2(1.0, 1.0), 1.42));
}

}  // namespace
}  // namespace lookout::planner
