// The four styles' cells. Each style makes its cell polygons; the shared
// walls are then found by matching edges (both cells compute a shared edge's
// end points the same way, up to rounding, so the points are keyed on a
// 10 micrometre grid).

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "lookout/scenarios/maze/maze.hpp"

namespace lookout::scenarios {

namespace {

using sim::Polygon;
using sim::Vec2;

Vec2 polar(double radius, double angle) { return {radius * std::cos(angle), radius * std::sin(angle)}; }

void addCell(Maze& maze, Polygon shape, Vec2 centre) { maze.cells.push_back({std::move(shape), centre}); }

// Square cells of side cell_size.
void rectangular(Maze& maze) {
  const MazeConfig& c = maze.config;
  const double s = c.cell_size;
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      Polygon p{{{x * s, y * s}, {(x + 1) * s, y * s}, {(x + 1) * s, (y + 1) * s}, {x * s, (y + 1) * s}}};
      addCell(maze, p, {(x + 0.5) * s, (y + 0.5) * s});
    }
  }
}

// Equilateral triangles whose centres are cell_size apart across an edge:
// the inradius is cell_size / 2, so the side is cell_size * sqrt(3). Kept:
// the triangles inside the hexagon of `size` triangles a side.
void hexagonal(Maze& maze) {
  const int n = maze.config.size;
  const double side = maze.config.cell_size * std::sqrt(3.0);
  const Vec2 e1(side, 0.0), e2(side / 2.0, side * std::sqrt(3.0) / 2.0);
  Polygon hexagon;
  for (int k = 0; k < 6; ++k) hexagon.points.push_back(polar(n * side, k * sim::kPi / 3.0));
  for (int b = -n; b < n; ++b) {
    for (int a = -2 * n; a < 2 * n; ++a) {
      const Vec2 p = a * e1 + b * e2;
      const Polygon up{{p, p + e1, p + e2}};
      const Polygon down{{p + e1, p + e1 + e2, p + e2}};
      for (const Polygon& t : {up, down}) {
        const Vec2 centre = (t.points[0] + t.points[1] + t.points[2]) / 3.0;
        if (sim::pointInPolygon(centre, hexagon)) addCell(maze, t, centre);
      }
    }
  }
}

// Flat-topped hexagons cell_size across the flats, in axial coordinates
// (q, r) with |q|, |r|, |q + r| < size.
void honeycomb(Maze& maze) {
  const int n = maze.config.size;
  const double radius = maze.config.cell_size / std::sqrt(3.0);  // centre to vertex
  for (int q = -(n - 1); q <= n - 1; ++q) {
    for (int r = -(n - 1); r <= n - 1; ++r) {
      if (std::abs(q + r) > n - 1) continue;
      const Vec2 centre(1.5 * radius * q, std::sqrt(3.0) * radius * (r + q / 2.0));
      Polygon p;
      for (int k = 0; k < 6; ++k) p.points.push_back(centre + polar(radius, k * sim::kPi / 3.0));
      addCell(maze, p, centre);
    }
  }
}

// A centre disc of radius cell_size, then `size` - 1 rings cell_size wide.
// Ring 1 has 6 sectors; a ring doubles its sectors when the inner arc of a
// sector would exceed 2 cell sizes. Arcs are sampled at multiples of
// 2 pi / m, m a multiple of the outer ring's sector count with steps of at
// most 0.25 m on the outer circle.
void circular(Maze& maze) {
  const int rings = maze.config.size;
  const double s = maze.config.cell_size;
  std::vector<int> sectors{1, 6};
  for (int r = 2; r < rings; ++r) {
    const int previous = sectors.back();
    sectors.push_back(2.0 * sim::kPi * r * s / previous > 2.0 * s ? 2 * previous : previous);
  }
  const int outer = sectors.back();
  const int m = outer * static_cast<int>(std::ceil(2.0 * sim::kPi * rings * s / 0.25 / outer));
  const double step = 2.0 * sim::kPi / m;
  Polygon disc;
  for (int j = 0; j < m; ++j) disc.points.push_back(polar(s, j * step));
  addCell(maze, disc, Vec2::Zero());
  for (int r = 1; r < rings; ++r) {
    const int per = m / sectors[r];
    for (int k = 0; k < sectors[r]; ++k) {
      Polygon p;
      for (int j = k * per; j <= (k + 1) * per; ++j) p.points.push_back(polar(r * s, j * step));
      for (int j = (k + 1) * per; j >= k * per; --j) p.points.push_back(polar((r + 1) * s, j * step));
      addCell(maze, p, polar((r + 0.5) * s, (k + 0.5) * per * step));
    }
  }
}

using PointKey = std::pair<long long, long long>;
PointKey key(const Vec2& p) { return {std::llround(p.x() * 1e5), std::llround(p.y() * 1e5)}; }

// Each polygon edge once; an edge found in two cells is their shared wall.
void findWalls(Maze& maze) {
  std::map<std::pair<PointKey, PointKey>, std::pair<int, sim::Segment>> first;  // edge -> its first cell
  std::map<std::pair<int, int>, int> wall_of;                                   // (a, b) -> wall index
  std::vector<std::tuple<int, int, sim::Segment>> edges;
  for (int c = 0; c < static_cast<int>(maze.cells.size()); ++c) {
    const auto& pts = maze.cells[c].shape.points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const sim::Segment seg{pts[i], pts[(i + 1) % pts.size()]};
      const PointKey ka = key(seg.a), kb = key(seg.b);
      auto [it, fresh] = first.try_emplace(std::minmax(ka, kb), c, seg);
      if (!fresh) {
        edges.emplace_back(it->second.first, c, seg);
        first.erase(it);
      }
    }
  }
  for (const auto& [edge, owner] : first) edges.emplace_back(owner.first, -1, owner.second);
  // Walls in a fixed order: by cell pair, the outside last for each cell.
  std::sort(edges.begin(), edges.end(), [](const auto& l, const auto& r) {
    const auto lk = std::make_pair(std::get<0>(l), std::get<1>(l) < 0 ? 1 << 30 : std::get<1>(l));
    const auto rk = std::make_pair(std::get<0>(r), std::get<1>(r) < 0 ? 1 << 30 : std::get<1>(r));
    if (lk != rk) return lk < rk;
    return std::make_pair(key(std::get<2>(l).a), key(std::get<2>(l).b)) <
           std::make_pair(key(std::get<2>(r).a), key(std::get<2>(r).b));
  });
  for (const auto& [a, b, seg] : edges) {
    auto [it, fresh] = wall_of.try_emplace({a, b}, static_cast<int>(maze.walls.size()));
    if (fresh) maze.walls.push_back({a, b, {}, false});
    maze.walls[it->second].segments.push_back(seg);
  }
}

}  // namespace

Maze mazeLayout(const MazeConfig& config) {
  Maze maze;
  maze.config = config;
  switch (config.style) {
    case MazeStyle::Rectangular: rectangular(maze); break;
    case MazeStyle::Hexagonal: hexagonal(maze); break;
    case MazeStyle::Honeycomb: honeycomb(maze); break;
    case MazeStyle::Circular: circular(maze); break;
  }
  findWalls(maze);
  return maze;
}

}  // namespace lookout::scenarios
