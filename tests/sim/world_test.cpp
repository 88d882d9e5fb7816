// The Box2D world: merged static geometry, bodies driven by velocity that stop
// at walls, contact events by pair kind, static ray casts, determinism.

#include "lookout/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lookout/sim/input_error.hpp"
#include "lookout/sim/merge_cells.hpp"
#include "lookout/sim/programmer_error.hpp"
#include "lookout/sim/rng.hpp"
#include "lookout/sim/walls.hpp"

namespace lookout::sim {
namespace {

const OccupancyGrid kNoGrid;

Polygon box(double x0, double y0, double x1, double y1) {
  return {{Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)}};
}

void run(World& world, int steps) {
  for (int i = 0; i < steps; ++i) world.step();
}

TEST(MergeBlockedCellsTest, SolidBlockIsOneRectangle) {
  OccupancyGrid grid(12, 12, 0.1, Vec2::Zero());
  for (int cy = 1; cy <= 10; ++cy)
    for (int cx = 1; cx <= 10; ++cx) grid.set(cx, cy, Cell::Occupied);
  const auto rects = mergeBlockedCells(grid);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].x0, 1);
  EXPECT_EQ(rects[0].y0, 1);
  EXPECT_EQ(rects[0].x1, 10);
  EXPECT_EQ(rects[0].y1, 10);
}

// An L (a row of 5 and a column of 4 above its first cell): the row, then
// the column: 2. A T (a stem of 3 under a bar of 5): the stem stops under the
// wider bar, which stays whole: 2. Unknown cells are blocked too.
TEST(MergeBlockedCellsTest, LAndTShapesAreTwoRectangles) {
  OccupancyGrid l(8, 8, 0.1, Vec2::Zero());
  for (int cx = 0; cx < 5; ++cx) l.set(cx, 0, Cell::Occupied);
  for (int cy = 1; cy < 5; ++cy) l.set(0, cy, Cell::Unknown);
  EXPECT_EQ(mergeBlockedCells(l).size(), 2u);

  OccupancyGrid t(8, 8, 0.1, Vec2::Zero());
  for (int cy = 0; cy < 3; ++cy) t.set(3, cy, Cell::Occupied);
  for (int cx = 1; cx < 6; ++cx) t.set(cx, 3, Cell::Occupied);
  EXPECT_EQ(mergeBlockedCells(t).size(), 2u);
  EXPECT_TRUE(mergeBlockedCells(OccupancyGrid(5, 5, 0.1, Vec2::Zero())).empty());
}

// On random grids the rectangles cover each blocked cell exactly once and no
// free cell.
TEST(MergeBlockedCellsTest, RectanglesTileTheBlockedCells) {
  Rng rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    OccupancyGrid grid(30, 20, 0.1, Vec2::Zero());
    for (int cy = 0; cy < 20; ++cy)
      for (int cx = 0; cx < 30; ++cx)
        if (rng.uniform() < 0.4) grid.set(cx, cy, Cell::Occupied);
    std::vector<int> cover(30 * 20, 0);
    for (const CellRect& r : mergeBlockedCells(grid))
      for (int cy = r.y0; cy <= r.y1; ++cy)
        for (int cx = r.x0; cx <= r.x1; ++cx) ++cover[grid.index(cx, cy)];
    for (int cy = 0; cy < 20; ++cy)
      for (int cx = 0; cx < 30; ++cx)
        ASSERT_EQ(cover[grid.index(cx, cy)], grid.blocked(cx, cy) ? 1 : 0);
  }
}

TEST(WorldTest, StaticShapesAreMergedCellsPlusWalls) {
  OccupancyGrid grid(12, 12, 0.1, Vec2::Zero());
  for (int cy = 1; cy <= 10; ++cy)
    for (int cx = 1; cx <= 10; ++cx) grid.set(cx, cy, Cell::Occupied);
  // One box from the grid, one convex wall, one concave wall (a chain).
  const Polygon l{{Vec2(5, 0), Vec2(6, 0), Vec2(6, 0.5), Vec2(5.5, 0.5), Vec2(5.5, 1), Vec2(5, 1)}};
  World world({}, grid, {box(3, 3, 4, 4), l});
  EXPECT_EQ(world.staticShapeCount(), 3);
}

// Free flight, no contact: 100 steps of 0.01 s at (0.3, -0.4) m/s and
// 0.5 rad/s move the robot by (0.3, -0.4) m and turn it 0.5 rad (Box2D works
// in single precision: 1e-4 tolerance).
TEST(WorldTest, VelocityIsAppliedEveryStep) {
  World world({}, kNoGrid, {});
  const BodyId robot = world.addRobot({1.0, 2.0, 0.0}, 0.34);
  world.setVelocity(robot, Vec2(0.3, -0.4), 0.5);
  run(world, 100);
  const Pose2 p = world.pose(robot);
  EXPECT_NEAR(p.x, 1.3, 1e-4);
  EXPECT_NEAR(p.y, 1.6, 1e-4);
  EXPECT_NEAR(p.yaw, 0.5, 1e-4);
  EXPECT_NEAR(world.time(), 1.0, 1e-12);
  EXPECT_EQ(world.steps(), 100);
  EXPECT_NEAR(world.linearVelocity(robot).x(), 0.3, 1e-6);
  EXPECT_NEAR(world.angularVelocity(robot), 0.5, 1e-6);
  EXPECT_EQ(world.kind(robot), BodyKind::Robot);
}

// A wall x in [2, 2.2]; the robot (radius 0.34) starts at x = 0 and is driven
// at +0.5 m/s for 6 s (3 m if nothing stopped it). Its centre must stay at
// least 0.34 m from the face x = 2, up to Box2D's linear slop (0.005 m):
// it ends at 2 - 0.34 - 0.01 (the polygon skin) = 1.65, within 0.01.
TEST(WorldTest, RobotDrivenAtAWallStopsAtIt) {
  World world({}, kNoGrid, {box(2.0, -1.0, 2.2, 1.0)});
  const BodyId robot = world.addRobot({0.0, 0.0, 0.0}, 0.34);
  world.setVelocity(robot, Vec2(0.5, 0.0), 0.0);
  for (int i = 0; i < 600; ++i) {
    world.step();
    ASSERT_LE(world.pose(robot).x, 2.0 - 0.34 + 0.005) << "step " << i;
  }
  EXPECT_NEAR(world.pose(robot).x, 1.65, 0.01);
  EXPECT_NEAR(world.pose(robot).y, 0.0, 1e-6);
  EXPECT_TRUE(world.touchingWall(robot));
  EXPECT_EQ(world.contacts().robot_wall, 1);  // one contact, however long it lasts
}

// The same against grid cells: a column of occupied cells x in [2, 2.1]
// on a 0.1 m grid from (0, -1).
TEST(WorldTest, RobotDrivenAtGridCellsStopsAtThem) {
  OccupancyGrid grid(30, 20, 0.1, Vec2(0.0, -1.0));
  for (int cy = 0; cy < 20; ++cy) grid.set(20, cy, Cell::Occupied);
  World world({}, grid, {});
  EXPECT_EQ(world.staticShapeCount(), 1);
  const BodyId robot = world.addRobot({0.5, 0.0, 0.0}, 0.34);
  world.setVelocity(robot, Vec2(0.7, 0.0), 0.0);
  for (int i = 0; i < 600; ++i) {
    world.step();
    ASSERT_LE(world.pose(robot).x, 2.0 - 0.34 + 0.005);
  }
  EXPECT_NEAR(world.pose(robot).x, 1.65, 0.01);
}

// Scripted pushes, one pair kind each:
//  robot (0, 0) driven at a standing human at (1, 0): robot-human;
//  humans at (0, 3) and (1, 3) walking into each other: human-human;
//  a human at (0.3, 6) walking into a wall x in [1, 2]: human-wall;
//  the robot, after the human, stopped, backed off and pushed again: a
//  second robot-human contact.
TEST(WorldTest, ContactsAreCountedByPairKind) {
  World world({}, kNoGrid, {box(1.0, 5.0, 2.0, 7.0)});
  const BodyId robot = world.addRobot({0.0, 0.0, 0.0}, 0.34);
  const BodyId standing = world.addHuman(Vec2(1.0, 0.0), 0.3);
  const BodyId left = world.addHuman(Vec2(0.0, 3.0), 0.3);
  const BodyId right = world.addHuman(Vec2(1.0, 3.0), 0.3);
  const BodyId walker = world.addHuman(Vec2(0.3, 6.0), 0.3);
  EXPECT_EQ(world.kind(standing), BodyKind::Human);

  world.setVelocity(robot, Vec2(0.5, 0.0), 0.0);
  world.setVelocity(left, Vec2(0.5, 0.0), 0.0);
  world.setVelocity(right, Vec2(-0.5, 0.0), 0.0);
  world.setVelocity(walker, Vec2(0.5, 0.0), 0.0);
  run(world, 100);  // gaps 0.36, 0.4 and 0.4 m close within 1 s (0.5 m each, 1 m together)
  EXPECT_TRUE(world.touching(robot, standing));
  EXPECT_TRUE(world.touching(left, right));
  EXPECT_FALSE(world.touching(robot, left));
  EXPECT_TRUE(world.touchingWall(walker));
  EXPECT_FALSE(world.touchingWall(robot));
  ContactCounts c = world.contacts();
  EXPECT_EQ(c.robot_human, 1);
  EXPECT_EQ(c.human_human, 1);
  EXPECT_EQ(c.human_wall, 1);
  EXPECT_EQ(c.robot_wall, 0);

  // Back off (and stop the pushed human), then push again.
  world.setVelocity(standing, Vec2::Zero(), 0.0);
  world.setVelocity(robot, Vec2(-0.5, 0.0), 0.0);
  run(world, 50);
  EXPECT_FALSE(world.touching(robot, standing));
  world.setVelocity(robot, Vec2(0.5, 0.0), 0.0);
  run(world, 100);
  EXPECT_EQ(world.contacts().robot_human, 2);
  EXPECT_EQ(world.contacts().human_human, 1);
}

// A box x in [2, 3]: a ray from (0, 0) to (4, 0) hits its face at a fraction
// of 2 / 4 = 0.5, whatever dynamic body stands in the way. A concave wall (a
// chain) on y in [1, 2] from x = 1: a ray up from (1.25, 0) to (1.25, 4) hits
// y = 1 at 1 / 4 = 0.25. Grid cells x in [1, 1.1] give 1 / 4 = 0.25 as well.
TEST(WorldTest, RayCastStaticFindsTheNearestStaticHit) {
  const Polygon l{{Vec2(1, 1), Vec2(1.5, 1), Vec2(1.5, 1.5), Vec2(2, 1.5), Vec2(2, 2), Vec2(1, 2)}};
  World world({}, kNoGrid, {box(2.0, -1.0, 3.0, 0.5), l});
  world.addHuman(Vec2(1.0, 0.0), 0.3);
  auto hit = world.rayCastStatic(Vec2(0, 0), Vec2(4, 0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 0.5, 1e-6);
  EXPECT_FALSE(world.rayCastStatic(Vec2(0, 0), Vec2(1.5, 0)).has_value());  // stops short
  EXPECT_FALSE(world.rayCastStatic(Vec2(0, -2), Vec2(4, -2)).has_value());  // passes below
  EXPECT_FALSE(world.rayCastStatic(Vec2(0, 0), Vec2(0, 0)).has_value());    // no length
  hit = world.rayCastStatic(Vec2(1.25, 0), Vec2(1.25, 4));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 0.25, 1e-6);

  OccupancyGrid grid(30, 20, 0.1, Vec2(0.0, -1.0));
  for (int cy = 0; cy < 20; ++cy) grid.set(10, cy, Cell::Occupied);
  World grid_world({}, grid, {});
  hit = grid_world.rayCastStatic(Vec2(0, 0), Vec2(4, 0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 0.25, 1e-6);
}

// Two worlds given the same calls give the same poses, bit for bit.
TEST(WorldTest, SameCallsSameResults) {
  auto simulate = [] {
    World world({}, kNoGrid, {box(2.0, -1.0, 2.2, 1.0), box(-2.2, -1.0, -2.0, 1.0)});
    const BodyId robot = world.addRobot({0.0, 0.1, 0.3}, 0.34);
    std::vector<BodyId> humans;
    for (int i = 0; i < 4; ++i) humans.push_back(world.addHuman(Vec2(-1.0 + 0.7 * i, 0.6 * (i % 2)), 0.3));
    Rng rng(5);
    std::vector<double> out;
    for (int step = 0; step < 500; ++step) {
      if (step % 10 == 0) {
        world.setVelocity(robot, Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)), rng.uniform(-1, 1));
        for (BodyId h : humans) world.setVelocity(h, Vec2(rng.uniform(-1.3, 1.3), rng.uniform(-1.3, 1.3)), 0.0);
      }
      world.step();
    }
    for (int b = 0; b < world.bodyCount(); ++b) {
      const Pose2 p = world.pose(b);
      out.insert(out.end(), {p.x, p.y, p.yaw});
    }
    const ContactCounts c = world.contacts();
    out.insert(out.end(), {double(c.robot_human), double(c.human_human), double(c.robot_wall), double(c.human_wall)});
    return out;
  };
  const std::vector<double> a = simulate();
  const std::vector<double> b = simulate();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
}

// A wall 1 mm thick (thinner than Box2D's weld distance) becomes a two-sided
// edge at x = 2: the robot still stops with its centre 0.34 m short of it, up
// to the slop; a wall under 1 cm in every direction is refused.
TEST(WorldTest, ThinWallsStillStopTheRobot) {
  Walls walls;
  walls.segments.push_back({Vec2(2.0, -1.0), Vec2(2.0, 1.0), 0.001});
  World world({}, kNoGrid, wallPolygons(walls));
  const BodyId robot = world.addRobot({0.0, 0.0, 0.0}, 0.34);
  world.setVelocity(robot, Vec2(0.5, 0.0), 0.0);
  run(world, 600);
  EXPECT_NEAR(world.pose(robot).x, 2.0 - 0.34 - 0.01, 0.006);  // 0.01: the edge skin
  EXPECT_EQ(world.contacts().robot_wall, 1);
  // A 4 mm box: its corners are closer than 1 cm, so it keeps no shape; the
  // reader refuses it with its line, the world as a broken precondition.
  EXPECT_FALSE(wallHasShape(box(0.0, 0.0, 0.004, 0.004)));
  EXPECT_TRUE(wallHasShape(box(0.0, 0.0, 0.02, 0.004)));  // 2 cm along x: two vertices stay
  EXPECT_THROW(World({}, kNoGrid, {box(0.0, 0.0, 0.004, 0.004)}), ProgrammerError);
}

TEST(WorldTest, StartsBox2DCannotHoldAreRefusedAndYawsWrapped) {
  // Box2D keeps floats: 1e300 would be infinity to it. A coordinate past
  // 1e6 m is refused; a huge but finite yaw is an angle like any other.
  World world({}, kNoGrid, {});
  EXPECT_THROW(world.addRobot({2e6, 0.0, 0.0}, 0.34), InputError);
  EXPECT_THROW(world.addHuman(Vec2(0.0, -1e300), 0.3), InputError);
  const BodyId robot = world.addRobot({1.0, 2.0, 7.0}, 0.34);
  // 7 rad is 7 - 2 pi = 0.7168 rad (to float precision).
  EXPECT_NEAR(world.pose(robot).yaw, 7.0 - 2.0 * kPi, 1e-6);
  const BodyId other = world.addRobot({5.0, 2.0, 1e300}, 0.34);
  EXPECT_TRUE(std::isfinite(world.pose(other).yaw));
}

TEST(WorldTest, NonFiniteVelocityIsAStop) {
  World world({}, kNoGrid, {});
  const BodyId human = world.addHuman(Vec2(0.0, 0.0), 0.3);
  world.setVelocity(human, Vec2(NAN, 1.0), 0.0);
  run(world, 10);
  EXPECT_EQ(world.pose(human).position(), Vec2(0.0, 0.0));
}

}  // namespace
}  // namespace lookout::sim
