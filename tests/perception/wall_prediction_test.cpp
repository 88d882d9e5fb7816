// A track's prediction that turns along walls: worked on a 6 m x 3 m room of
// 0.1 m cells with a one-cell border, so that the top wall's face is y = 2.9
// and a point's clearance below it is 2.9 - y. A person of radius 0.3 with the
// 0.1 m margin turns once their centre would come within 0.4 m of it, that
// is above y = 2.5.

#include "lookout/perception/wall_prediction.hpp"

#include <gtest/gtest.h>

#include "test_worlds.hpp"

namespace lookout::perception {
namespace {

class WallPredictionTest : public ::testing::Test {
 protected:
  WallPredictionTest() : grid_(test_worlds::walledGrid(6.0, 3.0)), field_(grid_) {}
  WallPredictionInput person(Vec2 position, Vec2 velocity) const {
    return WallPredictionInput{position, velocity, 0.7, 0.3, 0.1};
  }
  sim::OccupancyGrid grid_;
  sim::DistanceField field_;
};

TEST_F(WallPredictionTest, FarFromWallsItIsTheStraightLineBitForBit) {
  // From (3, 1.5) at (0.5, 0.1) m/s for 2 s: at most (4, 1.7), 1.2 m below the
  // top wall and 1.9 m left of the right one.
  const WallPredictionInput walker = person(Vec2(3.0, 1.5), Vec2(0.5, 0.1));
  const std::vector<Pose2> poses = predictAlongWalls(walker, &field_, 0.0, 0.1, 20);
  ASSERT_EQ(poses.size(), 21u);
  for (int k = 0; k <= 20; ++k) {
    const Vec2 straight = walker.position + walker.velocity * (0.0 + k * 0.1);
    EXPECT_EQ(poses[k].x, straight.x()) << k;
    EXPECT_EQ(poses[k].y, straight.y()) << k;
    EXPECT_EQ(poses[k].yaw, 0.7) << k;  // the track's yaw while straight
  }
}

TEST_F(WallPredictionTest, SlantingIntoAWallTurnsAlongItAtTheSameSpeed) {
  // From (1, 1.5) at (0.6, 0.8) m/s (1 m/s): y = 1.5 + 0.08 k. Pose 12 is at
  // (1.72, 2.46), 0.44 m below the wall; pose 13 would be at y = 2.54, 0.36 m:
  // the velocity loses its 0.8 m/s into the wall, and the 0.6 m/s left along
  // it is scaled back to 1 m/s: (1, 0). Pose k >= 13: (1.72 + 0.1 (k - 12), 2.46).
  const std::vector<Pose2> poses = predictAlongWalls(person(Vec2(1.0, 1.5), Vec2(0.6, 0.8)), &field_, 0.0, 0.1, 20);
  ASSERT_EQ(poses.size(), 21u);
  EXPECT_NEAR(poses[12].x, 1.72, 1e-12);
  EXPECT_NEAR(poses[12].y, 2.46, 1e-12);
  EXPECT_DOUBLE_EQ(poses[12].yaw, 0.7);
  for (int k = 13; k <= 20; ++k) {
    EXPECT_NEAR(poses[k].x, 1.72 + 0.1 * (k - 12), 1e-9) << k;
    EXPECT_NEAR(poses[k].y, 2.46, 1e-9) << k;
    EXPECT_NEAR(poses[k].yaw, 0.0, 1e-12) << k;  // now heading along the wall, +x
  }
  // A straight prediction would have ended at y = 3.1, in the wall.
  EXPECT_GE(field_.clearance(Vec2(poses.back().x, poses.back().y)), 0.4 - 1e-9);
}

TEST_F(WallPredictionTest, HeadOnIntoAWallThePersonStops) {
  // From (3, 1.5) straight up at 0.95 m/s: pose 10 at y = 2.45 (0.45 m below),
  // pose 11 would be at 2.545 (0.355 m): nothing is left along the wall, so
  // the person stops at (3, 2.45) and stays there.
  const std::vector<Pose2> poses = predictAlongWalls(person(Vec2(3.0, 1.5), Vec2(0.0, 0.95)), &field_, 0.0, 0.1, 20);
  for (int k = 10; k <= 20; ++k) {
    EXPECT_NEAR(poses[k].x, 3.0, 1e-12) << k;
    EXPECT_NEAR(poses[k].y, 2.45, 1e-12) << k;
  }
}

TEST_F(WallPredictionTest, AnUnseenTrackStartsWhereItHasWalkedTo) {
  // Unseen for 0.5 s: the first pose is 0.5 s on, (3, 1.975); then as above,
  // stopped at (3, 2.45) from pose 5 (0.5 + 0.5 s) on.
  const std::vector<Pose2> poses = predictAlongWalls(person(Vec2(3.0, 1.5), Vec2(0.0, 0.95)), &field_, 0.5, 0.1, 10);
  ASSERT_EQ(poses.size(), 11u);
  EXPECT_NEAR(poses[0].y, 1.975, 1e-12);
  EXPECT_NEAR(poses[5].y, 2.45, 1e-12);
  EXPECT_NEAR(poses[10].y, 2.45, 1e-12);
}

TEST_F(WallPredictionTest, WithoutAFieldItIsTheStraightLineEvenThroughAWall) {
  // The slanting walk of the test above, straight on: pose 20 at
  // (1 + 0.6 * 2, 1.5 + 0.8 * 2) = (2.2, 3.1), past the wall's face at 2.9.
  const WallPredictionInput walker = person(Vec2(1.0, 1.5), Vec2(0.6, 0.8));
  const std::vector<Pose2> poses = predictAlongWalls(walker, nullptr, 0.0, 0.1, 20);
  for (int k = 0; k <= 20; ++k) {
    const Vec2 straight = walker.position + walker.velocity * (0.0 + k * 0.1);
    EXPECT_EQ(poses[k].x, straight.x()) << k;
    EXPECT_EQ(poses[k].y, straight.y()) << k;
  }
  EXPECT_NEAR(poses[20].y, 3.1, 1e-12);
}

TEST_F(WallPredictionTest, AStandingPersonStaysPut) {
  const std::vector<Pose2> poses = predictAlongWalls(person(Vec2(2.0, 2.7), Vec2::Zero()), &field_, 0.0, 0.1, 5);
  for (const Pose2& p : poses) {
    EXPECT_EQ(p.x, 2.0);
    EXPECT_EQ(p.y, 2.7);
    EXPECT_EQ(p.yaw, 0.7);
  }
}

}  // namespace
}  // namespace lookout::perception
