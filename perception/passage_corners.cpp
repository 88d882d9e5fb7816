// The `corners` passage rule on one perception result (passage_corners.hpp).

#include "lookout/perception/passage_corners.hpp"

#include <cmath>
#include <deque>
#include <optional>
#include <vector>

namespace lookout::perception {

namespace {

struct Corner {
  int index = -1;        // into result.corners
  Vec2 at = Vec2::Zero();  // V1
  int hides = 0;         // +1: the hidden space is counter-clockwise of the corner's ray; -1: clockwise
  double distance = 0.0;
};

// The corners ahead: V1 within max_distance and max_bearing, in scan order;
// one within 0.2 m of a corner already kept (the same wall end seen by two
// ray pairs) is left out.
std::vector<Corner> cornersAhead(const PerceptionResult& result, const PassageConfig& config) {
  const Scan& scan = result.map_scan;
  const Vec2 robot = scan.sensor_pose.position();
  std::vector<Corner> kept;
  for (int i = 0; i < static_cast<int>(result.corners.size()); ++i) {
    const CornerPair& c = result.corners[i];
    const double distance = (c.v1 - robot).norm();
    if (distance > config.max_distance || std::abs(scan.angle(c.ray)) > config.max_bearing) continue;
    bool seen = false;
    for (const Corner& k : kept) seen = seen || (k.at - c.v1).norm() < 0.2;
    if (!seen) kept.push_back({i, c.v1, c.far_ray > c.ray ? 1 : -1, distance});
  }
  return kept;
}

bool wallWithin(const sim::DistanceField& field, const Vec2& p, double within) {
  return field.grid().blockedAt(p) || field.clearance(p) <= within;
}

// The blocked cell V1 lies on: V1 ends its ray on a blocked cell's face, so
// one of the cells around it. Nothing when none is blocked.
std::optional<sim::CellIndex> wallCell(const sim::OccupancyGrid& grid, const Vec2& v1) {
  const sim::CellIndex at = grid.cellOf(v1);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (grid.inBounds(at.x() + dx, at.y() + dy) && grid.blocked(at.x() + dx, at.y() + dy)) {
        return sim::CellIndex(at.x() + dx, at.y() + dy);
      }
    }
  }
  return std::nullopt;
}

// True when the obstacle holding `start` (its blocked cells, 8-connected)
// fits in a box of `extent` metres and does not reach the map's edge. The
// fill stops as soon as either fails, so it costs at most the box's cells.
bool smallObstacle(const sim::OccupancyGrid& grid, const sim::CellIndex& start, double extent) {
  const int limit = static_cast<int>(std::ceil(extent / grid.resolution()));
  sim::CellIndex lo = start, hi = start;
  // Every cell of an obstacle that passes lies within `limit` of start: a
  // window of that half-width holds the marks.
  const int side = 2 * limit + 1;
  std::vector<char> marked(static_cast<std::size_t>(side) * side, 0);
  auto mark = [&](const sim::CellIndex& c) {
    char& m = marked[static_cast<std::size_t>(c.y() - start.y() + limit) * side + (c.x() - start.x() + limit)];
    const bool was = m != 0;
    m = 1;
    return was;
  };
  mark(start);
  std::deque<sim::CellIndex> open{start};
  while (!open.empty()) {
    const sim::CellIndex c = open.front();
    open.pop_front();
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const sim::CellIndex n(c.x() + dx, c.y() + dy);
        if (!grid.inBounds(n.x(), n.y())) return false;
        if (!grid.blocked(n.x(), n.y())) continue;
        lo = lo.cwiseMin(n);
        hi = hi.cwiseMax(n);
        if ((hi - lo).maxCoeff() >= limit) return false;
        if (!mark(n)) open.push_back(n);
      }
    }
  }
  return true;
}

// Metres from `from` along the unit vector `direction` to the first blocked
// cell, by sphere tracing on the distance field (each step the clearance,
// which no wall is nearer than), to within 5 mm; max_range when none is met.
double castOnField(const sim::DistanceField& field, const Vec2& from, const Vec2& direction, double max_range) {
  double t = 0.0;
  while (t < max_range) {
    const Vec2 p = from + t * direction;
    if (field.grid().blockedAt(p)) return t;
    const double clearance = field.clearance(p);
    if (clearance < 0.005) return t;
    t += clearance;
  }
  return max_range;
}

void addHumans(const PerceptionResult& result, int corner, Passage& passage) {
  for (int h = 0; h < static_cast<int>(result.invisible_humans.size()); ++h) {
    if (result.invisible_humans[h].corner == corner) passage.humans.push_back(h);
  }
}

Passage made(PassageKind kind, const Vec2& apex, const Vec2& a, const Vec2& b) {
  Passage p;
  p.kind = kind;
  p.apex = apex;
  p.base_a = a;
  p.base_b = b;
  p.width = (a - b).norm();
  return p;
}

}  // namespace

Passage cornerPassage(const PerceptionResult& result, const sim::DistanceField& field, const PassageConfig& config) {
  const Scan& scan = result.map_scan;
  const Vec2 robot = scan.sensor_pose.position();
  const std::vector<Corner> corners = cornersAhead(result, config);
  std::vector<bool> used(corners.size(), false);
  auto nearest = [&](std::size_t i, std::size_t j) { return std::min(corners[i].distance, corners[j].distance); };

  // Doors: both jambs, the wall going on past each along the line between them.
  std::optional<std::pair<std::size_t, std::size_t>> door;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (corners[i].hides != 1) continue;
    for (std::size_t j = i + 1; j < corners.size(); ++j) {
      if (corners[j].hides != -1) continue;
      const Vec2 a = corners[i].at, b = corners[j].at;
      const double width = (b - a).norm();
      if (width < config.door_min || width > config.door_max) continue;
      const Vec2 u = (b - a) / width;
      // The jamb's wall goes on along the door's line, or (the end of a
      // corridor, seen from inside it) square to it towards the robot.
      const Vec2 square = (Vec2(-u.y(), u.x()).dot(robot - a) >= 0) ? Vec2(-u.y(), u.x()) : Vec2(u.y(), -u.x());
      auto jamb = [&](const Vec2& end, const Vec2& outwards) {
        return wallWithin(field, end + 0.25 * outwards, config.jamb_in_line) ||
               wallWithin(field, end + 0.25 * square, config.jamb_in_line);
      };
      if (!jamb(a, -u) || !jamb(b, u)) continue;
      used[i] = used[j] = true;
      if (!door || nearest(i, j) < nearest(door->first, door->second)) door = std::make_pair(i, j);
    }
  }
  if (door) {
    Passage p = made(PassageKind::Door, robot, corners[door->first].at, corners[door->second].at);
    addHumans(result, corners[door->first].index, p);
    addHumans(result, corners[door->second].index, p);
    return p;
  }

  // Pillars: the visible face between a corner hiding space clockwise and a
  // later one hiding space counter-clockwise, on one small obstacle.
  const sim::OccupancyGrid& grid = field.grid();
  std::optional<std::pair<std::size_t, std::size_t>> pillar;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (corners[i].hides != -1) continue;
    const auto cell_i = wallCell(grid, corners[i].at);
    if (!cell_i || !smallObstacle(grid, *cell_i, config.max_pillar)) continue;
    for (std::size_t j = i + 1; j < corners.size(); ++j) {
      if (corners[j].hides != 1) continue;
      if ((corners[j].at - corners[i].at).norm() > config.max_pillar * std::sqrt(2.0)) continue;
      const auto cell_j = wallCell(grid, corners[j].at);
      if (!cell_j || !smallObstacle(grid, *cell_j, config.max_pillar)) continue;
      used[i] = used[j] = true;
      if (!pillar || nearest(i, j) < nearest(pillar->first, pillar->second)) pillar = std::make_pair(i, j);
      break;
    }
  }
  if (pillar) {
    Passage p = made(PassageKind::Pillar, robot, corners[pillar->first].at, corners[pillar->second].at);
    addHumans(result, corners[pillar->first].index, p);
    addHumans(result, corners[pillar->second].index, p);
    return p;
  }

  // Wall passages: a lone wall end with a wall across from it.
  const Vec2 heading(std::cos(scan.sensor_pose.yaw), std::sin(scan.sensor_pose.yaw));
  std::optional<Passage> wall;
  double wall_distance = 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (used[i]) continue;
    const Vec2 c = corners[i].at;
    const Vec2 rel = c - robot;
    const bool left = heading.x() * rel.y() - heading.y() * rel.x() > 0;
    const Vec2 across = left ? Vec2(heading.y(), -heading.x()) : Vec2(-heading.y(), heading.x());
    // From just off the wall end, into the free space towards the robot.
    const Vec2 from = c + 0.5 * grid.resolution() * (across - heading);
    const double gap = castOnField(field, from, across, config.wall_max_gap + 0.01);
    if (gap < config.wall_min_gap || gap > config.wall_max_gap) continue;
    if (!wall || corners[i].distance < wall_distance) {
      wall = made(PassageKind::Wall, robot, c, from + gap * across);
      addHumans(result, corners[i].index, *wall);
      wall_distance = corners[i].distance;
    }
  }
  return wall.value_or(Passage{});
}

}  // namespace lookout::perception
