#pragma once
// Walls written in a scenario: thick segments, boxes and polygons. They become
// polygons for Box2D (exact shapes) and are rasterized onto an occupancy grid
// for sensing and the distance field.

#include <vector>

#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::sim {

struct WallSegment {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  double thickness = 0.1;  // m, the wall extends thickness / 2 on each side
};

struct WallBox {
  Vec2 center = Vec2::Zero();
  Vec2 size = Vec2(1.0, 1.0);  // m, full width and height
  double yaw = 0.0;
};

struct Walls {
  std::vector<WallSegment> segments;
  std::vector<WallBox> boxes;
  std::vector<Polygon> polygons;

  bool empty() const { return segments.empty() && boxes.empty() && polygons.empty(); }
};

// Every wall as a polygon, counter-clockwise.
std::vector<Polygon> wallPolygons(const Walls& walls);

// Marks as occupied every cell whose square overlaps a wall polygon (so that a
// wall thinner than a cell still blocks sensing).
void rasterizeWalls(const std::vector<Polygon>& polygons, OccupancyGrid& grid);

// A free grid that covers every wall with margin metres to spare, walls drawn in.
OccupancyGrid gridForWalls(const std::vector<Polygon>& polygons, double resolution, double margin);

}  // namespace lookout::sim
