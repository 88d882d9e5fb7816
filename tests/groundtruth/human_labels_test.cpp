// Labels of detected invisible humans, emergence points and occluding
// corners on the wall of groundtruth_maps.hpp: x in [3, 3.2], y in [4, 6],
// the robot at (1, 5) facing +x.

#include <gtest/gtest.h>

#include "lookout/groundtruth/emergence_points.hpp"
#include "lookout/groundtruth/human_labels.hpp"
#include "groundtruth_maps.hpp"

namespace lookout::groundtruth {
namespace {

class WallAhead : public ::testing::Test {
 protected:
  sim::OccupancyGrid grid = testing::wallAhead();
  sim::DistanceField field{grid};
  sim::Pose2 robot{1.0, 5.0, 0.0};
  SensorView view;
  HumanVerdict at(double x, double y) { return labelInvisibleHuman(field, robot, view, {x, y}); }
};

TEST_F(WallAhead, EachLabelAndItsReason) {
  // (3.55, 5): 0.35 m behind the wall's back face (fits: >= 0.3), hidden
  // (half-width asin(0.3 / 2.55) = 6.8 deg < the wall's 26.6 deg), and a
  // step away (a 0.9 m disc reaches x = 2.65, in front of the wall): true.
  EXPECT_EQ(at(3.55, 5.0).label, HumanLabel::True);
  // (3.4, 5): hidden but 0.2 m from the back face: overlap.
  EXPECT_EQ(at(3.4, 5.0).label, HumanLabel::Overlap);
  EXPECT_EQ(at(3.4, 5.0).reason, HumanReason::TouchesObstacle);
  // (3.1, 5): in the wall.
  EXPECT_EQ(at(3.1, 5.0).reason, HumanReason::InWall);
  // (2.5, 5): in front of the wall, in plain view.
  EXPECT_EQ(at(2.5, 5.0).reason, HumanReason::InView);
  // (6, 5): hidden, and a 0.9 m disc (half-width asin(0.9 / 5) = 10.4 deg) is still in the shadow.
  EXPECT_EQ(at(6.0, 5.0).label, HumanLabel::False);
  EXPECT_EQ(at(6.0, 5.0).reason, HumanReason::FarFromView);
}

TEST_F(WallAhead, TwoCornersHidingOppositeSides) {
  const Sweep sweep = sweepView(grid, robot, view);
  ASSERT_EQ(sweep.ranges.size(), 2701u);  // 270 deg every 0.1 deg
  const auto corners = occludingCorners(sweep);
  ASSERT_EQ(corners.size(), 2u);
  // In sweep order (counter-clockwise): the lower corner first, hiding space
  // clockwise of it (below its ray), then the upper one.
  EXPECT_NEAR(corners[0].corner.x(), 3.0, 1e-9);
  EXPECT_NEAR(corners[0].corner.y(), 4.0, 0.005);  // 0.1 deg at 2.24 m is 3.9 mm
  EXPECT_EQ(corners[0].hidden_side, -1);
  EXPECT_NEAR(corners[1].corner.y(), 6.0, 0.005);
  EXPECT_EQ(corners[1].hidden_side, 1);
  EXPECT_NEAR(corners[1].bearing, std::atan2(1.0, 2.0), 0.002);
}

// Behind the upper corner (3, 6): the disc must sit 0.3 m below the shadow's
// edge y = 5 + (x - 1) / 2, i.e. (x - 3) - 2 (y - 6) >= 0.3 sqrt(5) = 0.671,
// and 0.3 m clear of the back face, x >= 3.5. The point of that region
// nearest (3, 6) is (3.5, 5.915), 0.507 m away; on the 5 cm search grid
// around the swept corner (3, 5.996) the first to pass is within a cell of it.
TEST_F(WallAhead, EmergencePointJustBehindTheCorner) {
  const Sweep sweep = sweepView(grid, robot, view);
  const auto points = emergencePoints(field, sweep, view);
  ASSERT_EQ(points.size(), 2u);
  const sim::Vec2 upper = points[1].position;
  EXPECT_NEAR(upper.x(), 3.5, 0.06);
  EXPECT_NEAR(upper.y(), 5.9, 0.06);
  EXPECT_EQ(labelInvisibleHuman(field, robot, view, upper).label, HumanLabel::True);
  // The mirror image below the lower corner.
  EXPECT_NEAR(points[0].position.x(), 3.5, 0.06);
  EXPECT_NEAR(points[0].position.y(), 4.1, 0.06);
}

// No corner farther than 5 m or beyond 90 degrees of the heading counts:
// facing away from the wall (yaw pi), both corners are at 153 degrees.
TEST_F(WallAhead, CornersBehindTheRobotAreNotCounted) {
  const Sweep sweep = sweepView(grid, {1.0, 5.0, sim::kPi}, view);
  EXPECT_TRUE(occludingCorners(sweep).empty());
}

}  // namespace
}  // namespace lookout::groundtruth
