// A human reacts to the robot only while it sees it: in its field of view
// and with a clear line of sight. Otherwise the robot's force is exactly zero.

#include <gtest/gtest.h>

#include <cmath>

#include "agents_fixture.hpp"

namespace lookout::agents {
namespace {

using testing::SmallWorld;

// The human standing at (0, 0) and facing its first waypoint (+x by default),
// the robot at `robot`: what one beforePhysics makes of it, in a fresh world.
struct Sight {
  bool sees = false;
  Vec2 robot_force = Vec2::Zero();
};

Sight lookAt(const sim::OccupancyGrid& grid, const Vec2& robot, const Vec2& waypoint = {10.0, 0.0}) {
  SmallWorld w(grid);
  Crowd crowd({testing::walker({0.0, 0.0}, {waypoint})}, w.world, w.field);
  crowd.beforePhysics(0.0, w.world.timeStep(), testing::robotAt(robot));
  return {crowd.states()[0].sees_robot, crowd.forces()[0].robot};
}

sim::OccupancyGrid openGrid() { return testing::freeGrid(30.0, 30.0, 0.05, {-15.0, -15.0}); }

TEST(RobotSight, InFrontTheRobotPushesTheHumanBack) {
  // Robot 1.5 m ahead, both at rest, circular distance b = 1.5 (no relative
  // velocity): A exp((r + R - b) / B) = 3 exp((0.3 + 0.34 - 1.5) / 0.4) =
  // 3 exp(-2.15) = 0.3494 m/s^2, straight ahead so w = 1; along -x, plus the
  // evasion share 0.5 * 0.3494 = 0.1747 to the right of the robot's direction (-y).
  const Sight s = lookAt(openGrid(), {1.5, 0.0});
  EXPECT_TRUE(s.sees);
  EXPECT_NEAR(s.robot_force.x(), -0.3494, 1e-4);
  EXPECT_NEAR(s.robot_force.y(), -0.1747, 1e-4);
}

TEST(RobotSight, BehindTheHumanTheRobotIsIgnored) {
  // 1.5 m straight behind, and 100 degrees off the heading: outside 180 degrees.
  const Sight behind = lookAt(openGrid(), {-1.5, 0.0});
  EXPECT_FALSE(behind.sees);
  EXPECT_EQ(behind.robot_force, Vec2::Zero());
  const double a = 100.0 * sim::kPi / 180.0;
  EXPECT_EQ(lookAt(openGrid(), {1.5 * std::cos(a), 1.5 * std::sin(a)}).robot_force, Vec2::Zero());
  // At 80 degrees it is seen (and pushes).
  const double b = 80.0 * sim::kPi / 180.0;
  EXPECT_NE(lookAt(openGrid(), {1.5 * std::cos(b), 1.5 * std::sin(b)}).robot_force, Vec2::Zero());
}

TEST(RobotSight, BehindAWallTheRobotIsIgnored) {
  // A wall 10 cm thick at x in [0.8, 0.9], from y = -1 to 1, between the human
  // at (0, 0) and the robot 1.5 m ahead.
  sim::OccupancyGrid grid = openGrid();
  testing::fillBox(grid, {0.8, -1.0}, {0.9, 1.0});
  const Sight hidden = lookAt(grid, {1.5, 0.0});
  EXPECT_FALSE(hidden.sees);
  EXPECT_EQ(hidden.robot_force, Vec2::Zero());
  // Past the wall's end (robot at (1.5, 2), the human facing (10, 2)) it is seen.
  const Sight past_the_end = lookAt(grid, {1.5, 2.0}, {10.0, 2.0});
  EXPECT_TRUE(past_the_end.sees);
  EXPECT_NE(past_the_end.robot_force, Vec2::Zero());
}

TEST(RobotSight, ADiagonalOneCellWallHidesTheRobot) {
  // Cells (k, k) occupied at 10 cm, k = 0..29, in a grid from (0, 0): a
  // staircase whose cells touch only at corners, the line y = x. The human at
  // (2.55, 1.45), 0.78 m below it, faces the robot at (1.45, 2.55), its mirror
  // image: straight ahead, 1.56 m away. The segment between runs along
  // x + y = 4 through the corner (2, 2) of wall cells (19, 19) and (20, 20).
  const auto sees = [](bool with_wall) {
    sim::OccupancyGrid grid(30, 30, 0.1, Vec2::Zero());
    if (with_wall) {
      for (int k = 0; k < 30; ++k) grid.set(k, k, sim::Cell::Occupied);
    }
    SmallWorld w(grid);
    Crowd crowd({testing::walker({2.55, 1.45}, {{1.45, 2.55}})}, w.world, w.field);
    crowd.beforePhysics(0.0, w.world.timeStep(), testing::robotAt({1.45, 2.55}));
    EXPECT_EQ(crowd.states()[0].sees_robot, crowd.forces()[0].robot != Vec2::Zero());
    return crowd.states()[0].sees_robot;
  };
  EXPECT_FALSE(sees(true));
  EXPECT_TRUE(sees(false));  // the same two without the wall
}

}  // namespace
}  // namespace lookout::agents
