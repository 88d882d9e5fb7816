// Small worlds for the agent tests.

#include "agents_fixture.hpp"

#include <cmath>

namespace lookout::agents::testing {

namespace {

sim::OccupancyGrid gridForWorld(const sim::OccupancyGrid& grid, const std::vector<sim::Polygon>& polygons) {
  // With exact polygons the world takes them alone: the grid (their
  // rasterization) would otherwise add a second, fatter copy.
  return polygons.empty() ? grid : sim::OccupancyGrid();
}

}  // namespace

SmallWorld::SmallWorld(sim::OccupancyGrid grid_in, std::vector<sim::Polygon> polygons)
    : grid(std::move(grid_in)),
      field(grid),
      world(sim::WorldConfig{}, gridForWorld(grid, polygons), polygons) {}

sim::OccupancyGrid freeGrid(double width_m, double height_m, double resolution, const Vec2& origin) {
  return sim::OccupancyGrid(static_cast<int>(std::lround(width_m / resolution)),
                            static_cast<int>(std::lround(height_m / resolution)), resolution, origin);
}

void fillBox(sim::OccupancyGrid& grid, const Vec2& lo, const Vec2& hi) {
  for (int cy = 0; cy < grid.height(); ++cy) {
    for (int cx = 0; cx < grid.width(); ++cx) {
      const Vec2 c = grid.cellCenter(cx, cy);
      if (c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y()) {
        grid.set(cx, cy, sim::Cell::Occupied);
      }
    }
  }
}

HumanConfig walker(const Vec2& start, const std::vector<Vec2>& route) {
  HumanConfig human;
  human.start = start;
  for (const Vec2& p : route) human.route.push_back({p, 0.0});
  return human;
}

RobotView robotAt(const Vec2& position, double radius) {
  RobotView robot;
  robot.pose = {position.x(), position.y(), 0.0};
  robot.radius = radius;
  return robot;
}

void step(SmallWorld& w, Crowd& crowd, const RobotView& robot) {
  crowd.beforePhysics(w.world.time(), w.world.timeStep(), robot);
  w.world.step();
  crowd.afterPhysics();
}

bool clearOfWalls(const SmallWorld& w, const Crowd& crowd) {
  for (int i = 0; i < crowd.size(); ++i) {
    const Vec2& p = crowd.states()[i].position;
    if (!w.grid.contains(p)) continue;  // no walls beyond the grid
    if (w.field.clearance(p) < crowd.configs()[i].radius - kWallTolerance) return false;
  }
  return true;
}

}  // namespace lookout::agents::testing
