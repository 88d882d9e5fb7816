#pragma once
// Small worlds for the agent tests: a grid with a few walls drawn in, its
// distance field and a Box2D world built from it, plus the episode's order of
// calls for one physics step.

#include <vector>

#include "lookout/agents/crowd.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/occupancy_grid.hpp"
#include "lookout/sim/world.hpp"

namespace lookout::agents::testing {

// The grid, its field and the world, built in that order (the crowd keeps
// references to the field and the world, so make it after this).
struct SmallWorld {
  // Static bodies from the grid's blocked cells; or, when polygons are given,
  // from those exact polygons alone (the grid is then their rasterization,
  // gridForWalls, used for the field only).
  explicit SmallWorld(sim::OccupancyGrid grid_in, std::vector<sim::Polygon> polygons = {});

  sim::OccupancyGrid grid;
  sim::DistanceField field;
  sim::World world;
};

// A free grid of width x height metres with its lower-left corner at origin.
sim::OccupancyGrid freeGrid(double width_m, double height_m, double resolution, const Vec2& origin);

// Marks occupied every cell whose centre lies in the box [lo, hi].
void fillBox(sim::OccupancyGrid& grid, const Vec2& lo, const Vec2& hi);

// A human starting at `start` that walks `route` (no waits) from t = 0.
HumanConfig walker(const Vec2& start, const std::vector<Vec2>& route);

// The robot standing at `position`, far from everything by default.
RobotView robotAt(const Vec2& position, double radius = 0.34);

// One physics step, in the episode's order.
void step(SmallWorld& w, Crowd& crowd, const RobotView& robot);

// The guard of the brief: after a step no human's centre is nearer a wall
// than its radius minus 2 cm, by the distance field.
constexpr double kWallTolerance = 0.02;
bool clearOfWalls(const SmallWorld& w, const Crowd& crowd);

}  // namespace lookout::agents::testing
