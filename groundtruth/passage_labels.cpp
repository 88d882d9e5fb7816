#include "lookout/groundtruth/passage_labels.hpp"

#include <cmath>
#include <deque>
#include <optional>

#include "lookout/groundtruth/sensor_view.hpp"

namespace lookout::groundtruth {

namespace {

// True when the blocked cells 8-connected to `start` fit in a box of
// `extent` metres and stay off the map's edge.
bool isolatedObstacle(const sim::OccupancyGrid& grid, sim::CellIndex start, double extent) {
  if (!grid.inBounds(start.x(), start.y()) || !grid.blocked(start.x(), start.y())) return false;
  const int limit = static_cast<int>(std::ceil(extent / grid.resolution()));
  sim::CellIndex lo = start, hi = start;
  std::vector<char> seen(grid.cells().size(), 0);
  std::deque<sim::CellIndex> queue{start};
  seen[grid.index(start.x(), start.y())] = 1;
  while (!queue.empty()) {
    const sim::CellIndex c = queue.front();
    queue.pop_front();
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        const sim::CellIndex n(c.x() + dx, c.y() + dy);
        if (!grid.inBounds(n.x(), n.y())) return false;  // reaches the edge: part of the outside
        if (!grid.blocked(n.x(), n.y()) || seen[grid.index(n.x(), n.y())]) continue;
        seen[grid.index(n.x(), n.y())] = 1;
        lo = lo.cwiseMin(n);
        hi = hi.cwiseMax(n);
        if ((hi - lo).maxCoeff() >= limit) return false;
        queue.push_back(n);
      }
    }
  }
  return true;
}

// The blocked cell a corner's ray ends on: the end point lies on a blocked
// cell's face, so one of the cells touching it (a ray that grazes the
// corner may end on either side of a cell line). (-1, -1) when none is.
sim::CellIndex hitCell(const sim::OccupancyGrid& grid, const Sweep& sweep, std::size_t ray) {
  const sim::CellIndex at = grid.cellOf(sweep.end(ray));
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      const sim::CellIndex c(at.x() + dx, at.y() + dy);
      if (grid.inBounds(c.x(), c.y()) && grid.blocked(c.x(), c.y())) return c;
    }
  }
  return {-1, -1};
}

bool wallNear(const sim::DistanceField& field, const Vec2& p, double within) {
  return field.grid().blockedAt(p) || field.clearance(p) <= within;
}

}  // namespace

const sim::NameTable<PassageKind>& passageKindNames() {
  static const sim::NameTable<PassageKind> table{{PassageKind::None, "none"},
                                                 {PassageKind::Door, "door"},
                                                 {PassageKind::Pillar, "pillar"},
                                                 {PassageKind::Wall, "wall"}};
  return table;
}

PassageTruth passageAhead(const sim::DistanceField& field, const Sweep& sweep, const PassageRules& rules) {
  const sim::OccupancyGrid& grid = field.grid();
  CornerLimits limits;
  limits.max_distance = rules.max_distance;
  limits.max_bearing = rules.max_bearing;
  const std::vector<OccludingCorner> corners = occludingCorners(sweep, limits);
  const Vec2 robot = sweep.sensor.position();
  std::vector<bool> used(corners.size(), false);
  std::optional<PassageTruth> door, pillar, wall;
  auto nearer = [](const std::optional<PassageTruth>& best, double d) { return !best || d < best->distance; };

  // Doors: a corner hiding space counter-clockwise (its gap opens towards
  // higher angles) followed by one hiding space clockwise.
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (corners[i].hidden_side != 1) continue;
    for (std::size_t j = i + 1; j < corners.size(); ++j) {
      if (corners[j].hidden_side != -1) continue;
      const Vec2 a = corners[i].corner, b = corners[j].corner;
      const double width = (b - a).norm();
      if (width < rules.min_door || width > rules.max_door) continue;
      const Vec2 u = (b - a) / width;
      // Each end's wall runs on along the line (a door in a wall) or back
      // towards the robot, square to it (a corridor's end, seen from inside).
      Vec2 back(-u.y(), u.x());
      if (back.dot(robot - a) < 0) back = -back;
      auto walled = [&](const Vec2& end, const Vec2& on) {
        return wallNear(field, end + 0.25 * on, rules.in_line) || wallNear(field, end + 0.25 * back, rules.in_line);
      };
      if (!walled(a, -u) || !walled(b, u)) continue;
      used[i] = used[j] = true;
      const double d = std::min((a - robot).norm(), (b - robot).norm());
      if (nearer(door, d)) door = PassageTruth{PassageKind::Door, a, b, d};
    }
  }
  // Pillars: a corner whose own obstacle is small and isolated, hiding space
  // clockwise of it, and a later corner on the same obstacle hiding space
  // counter-clockwise.
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (corners[i].hidden_side != -1) continue;
    const sim::CellIndex cell = hitCell(grid, sweep, corners[i].ray);
    if (!isolatedObstacle(grid, cell, rules.max_pillar)) continue;
    for (std::size_t j = i + 1; j < corners.size(); ++j) {
      if (corners[j].hidden_side != 1) continue;
      if ((corners[j].corner - corners[i].corner).norm() > rules.max_pillar * std::sqrt(2.0)) continue;
      if (!isolatedObstacle(grid, hitCell(grid, sweep, corners[j].ray), rules.max_pillar)) continue;
      used[i] = used[j] = true;
      const double d = std::min((corners[i].corner - robot).norm(), (corners[j].corner - robot).norm());
      if (nearer(pillar, d)) pillar = PassageTruth{PassageKind::Pillar, corners[i].corner, corners[i].corner, d};
      break;
    }
  }
  // Wall passages: a lone wall end with a wall across from it.
  const Vec2 heading(std::cos(sweep.sensor.yaw), std::sin(sweep.sensor.yaw));
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (used[i]) continue;
    const Vec2 c = corners[i].corner;
    const Vec2 rel = c - robot;
    const double side = heading.x() * rel.y() - heading.y() * rel.x();  // > 0: left of the heading
    const Vec2 across = side > 0 ? Vec2(heading.y(), -heading.x()) : Vec2(-heading.y(), heading.x());
    // Start just off the corner's wall, into free space (half a cell across
    // and half a cell back towards the robot), then look across.
    const Vec2 from = c + 0.5 * grid.resolution() * (across - heading);
    const double gap = castRay(grid, from, std::atan2(across.y(), across.x()), rules.max_wall_gap + 0.01);
    if (gap < rules.min_wall_gap || gap > rules.max_wall_gap) continue;
    const double d = rel.norm();
    if (nearer(wall, d)) wall = PassageTruth{PassageKind::Wall, c, from + gap * across, d};
  }
  if (door) return *door;
  if (pillar) return *pillar;
  if (wall) return *wall;
  return {};
}

}  // namespace lookout::groundtruth
