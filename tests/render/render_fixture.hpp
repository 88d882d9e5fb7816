#pragma once
// Hand-made scenes for the render tests: grids, episode info
// and step records built directly, with no episode, planner or perception
// code involved.

#include <string>
#include <vector>

#include "lookout/scenarios/episode_observer.hpp"
#include "lookout/scenarios/step_record.hpp"
#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::render::testing {

// A temporary folder under the build tree, emptied on creation.
std::string freshDir(const std::string& name);

// Door scene: a 12 x 8 m room (5 cm cells) split by a wall at x = 6..6.2 with
// a 1.2 m door at y = 3.4..4.6, walls around the outside.
sim::OccupancyGrid doorGrid();
std::vector<sim::Polygon> doorWalls();

// Map scan of `grid` from `pose` by marching each ray in 1 cm steps (good
// enough for pictures): 1081 rays over 270 degrees, 7 m.
perception::Scan marchScan(const sim::OccupancyGrid& grid, const sim::Pose2& pose);

// A full step of the door scene at time t: scan, corners, invisible humans,
// a door passage, a visible and a hidden human, a plan, a global path.
scenarios::StepRecord doorRecord(const sim::OccupancyGrid& grid, double t);

scenarios::EpisodeInfo doorInfo(const sim::OccupancyGrid& grid, int width, int height);

}  // namespace lookout::render::testing
