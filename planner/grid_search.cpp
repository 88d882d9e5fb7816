// A* on the inflated grid: 8-connected, no cut corners, octile heuristic.

#include "planner/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace lookout::planner {

namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

struct HeapNode {
  double f;
  double g;
  int cell;
};

// std::push_heap keeps the "largest" on top: here the smallest f, then the largest g.
bool lowerPriority(const HeapNode& a, const HeapNode& b) {
  if (a.f != b.f) return a.f > b.f;
  return a.g < b.g;
}

struct Move {
  int dx;
  int dy;
  double length;  // in cells
};
constexpr Move kMoves[8] = {{1, 0, 1.0},     {-1, 0, 1.0},     {0, 1, 1.0},     {0, -1, 1.0},
                            {1, 1, kSqrt2},  {1, -1, kSqrt2},  {-1, 1, kSqrt2}, {-1, -1, kSqrt2}};

}  // namespace

GridSearchResult searchGrid(const InflatedGrid& grid, int start, int goal) {
  GridSearchResult result;
  const int width = grid.width();
  const std::size_t cells = static_cast<std::size_t>(width) * static_cast<std::size_t>(grid.height());
  const double resolution = grid.resolution();
  const int goal_x = goal % width;
  const int goal_y = goal / width;

  // Octile distance to the goal, in metres: the cost of the best obstacle-free path.
  auto heuristic = [&](int cx, int cy) {
    const int dx = std::abs(cx - goal_x);
    const int dy = std::abs(cy - goal_y);
    return resolution * (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
  };

  std::vector<double> g(cells, std::numeric_limits<double>::infinity());
  std::vector<int> parent(cells, -1);
  std::vector<std::uint8_t> closed(cells, 0);
  std::vector<HeapNode> heap;
  heap.reserve(1024);

  g[start] = 0.0;
  heap.push_back({heuristic(start % width, start / width), 0.0, start});
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), lowerPriority);
    const HeapNode node = heap.back();
    heap.pop_back();
    if (closed[node.cell]) continue;  // a stale entry: the cell was reached cheaper
    closed[node.cell] = 1;
    ++result.expanded;
    if (node.cell == goal) break;

    // Relax the eight neighbours; a diagonal needs both side cells free.
    const int cx = node.cell % width;
    const int cy = node.cell / width;
    const double factor_here = grid.costFactor(node.cell);
    for (const Move& move : kMoves) {
      const int nx = cx + move.dx;
      const int ny = cy + move.dy;
      if (!grid.traversable(nx, ny)) continue;
      if (move.dx != 0 && move.dy != 0 &&
          (!grid.traversable(cx + move.dx, cy) || !grid.traversable(cx, cy + move.dy))) {
        continue;
      }
      const int next = grid.index(nx, ny);
      if (closed[next]) continue;
      const double step = move.length * resolution * 0.5 * (factor_here + grid.costFactor(next));
      const double g_next = node.g + step;
      if (g_next < g[next]) {
        g[next] = g_next;
        parent[next] = node.cell;
        heap.push_back({g_next + heuristic(nx, ny), g_next, next});
        std::push_heap(heap.begin(), heap.end(), lowerPriority);
      }
    }
  }

  if (!closed[goal]) return result;
  result.found = true;
  result.cost = g[goal];
  for (int cell = goal; cell != -1; cell = parent[cell]) result.cells.push_back(cell);
  std::reverse(result.cells.begin(), result.cells.end());
  return result;
}

}  // namespace lookout::planner
