// A* on the inflated grid: 8-connected, no cut corners, octile heuristic. The
// open set is a binary heap of cell indices keyed by flat per-cell f and g
// arrays, with each cell's heap position kept so that a cheaper path to an open
// cell moves it up in place (decrease-key) instead of adding a duplicate.

#include "planner/global/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

namespace lookout::planner {

namespace {

constexpr double kSqrt2 = 1.41421356237309504880;

struct Move {
  int dx;
  int dy;
  double length;  // in cells
};
constexpr Move kMoves[8] = {{1, 0, 1.0},    {-1, 0, 1.0},    {0, 1, 1.0},     {0, -1, 1.0},
                            {1, 1, kSqrt2}, {1, -1, kSqrt2}, {-1, 1, kSqrt2}, {-1, -1, kSqrt2}};

// The open set. Smallest f on top; equal f: the larger g (the deeper node).
class OpenHeap {
 public:
  OpenHeap(const std::vector<double>& f, const std::vector<double>& g, std::size_t cells)
      : f_(f), g_(g), position_(cells, -1) {}

  bool empty() const { return heap_.empty(); }

  // Adds the cell, or moves it up after its f dropped.
  void pushOrDecrease(int cell) {
    if (position_[cell] < 0) {
      position_[cell] = static_cast<int>(heap_.size());
      heap_.push_back(cell);
    }
    siftUp(position_[cell]);
  }

  int pop() {
    const int top = heap_.front();
    position_[top] = -1;
    const int last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      position_[last] = 0;
      siftDown(0);
    }
    return top;
  }

 private:
  bool before(int a, int b) const {
    if (f_[a] != f_[b]) return f_[a] < f_[b];
    return g_[a] > g_[b];
  }
  void place(int slot, int cell) {
    heap_[slot] = cell;
    position_[cell] = slot;
  }
  void siftUp(int slot) {
    const int cell = heap_[slot];
    while (slot > 0) {
      const int parent = (slot - 1) / 2;
      if (!before(cell, heap_[parent])) break;
      place(slot, heap_[parent]);
      slot = parent;
    }
    place(slot, cell);
  }
  void siftDown(int slot) {
    const int cell = heap_[slot];
    const int size = static_cast<int>(heap_.size());
    for (;;) {
      int child = 2 * slot + 1;
      if (child >= size) break;
      if (child + 1 < size && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], cell)) break;
      place(slot, heap_[child]);
      slot = child;
    }
    place(slot, cell);
  }

  const std::vector<double>& f_;
  const std::vector<double>& g_;
  std::vector<int> position_;  // slot in heap_, -1 when not open
  std::vector<int> heap_;
};

}  // namespace

GridSearchResult searchGrid(const InflatedGrid& grid, int start, int goal) {
  GridSearchResult result;
  const int width = grid.width();
  const std::size_t cells =
      static_cast<std::size_t>(width) * static_cast<std::size_t>(grid.height());
  const double resolution = grid.resolution();
  const int goal_x = goal % width;
  const int goal_y = goal / width;

  // Octile distance to the goal, in metres: the cost of the best obstacle-free path.
  auto heuristic = [&](int cx, int cy) {
    const int dx = std::abs(cx - goal_x);
    const int dy = std::abs(cy - goal_y);
    return resolution * (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
  };

  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> g(cells, infinity);
  std::vector<double> f(cells, infinity);
  std::vector<int> parent(cells, -1);
  std::vector<std::uint8_t> closed(cells, 0);
  OpenHeap open(f, g, cells);

  g[start] = 0.0;
  f[start] = heuristic(start % width, start / width);
  open.pushOrDecrease(start);
  while (!open.empty()) {
    const int cell = open.pop();
    closed[cell] = 1;
    ++result.expanded;
    if (cell == goal) break;

    // Relax the eight neighbours; a diagonal needs both side cells free. A
    // traversable cell is never on the border, so no bounds checks are needed.
    const double factor_here = grid.costFactor(cell);
    const int cx = cell % width;
    const int cy = cell / width;
    for (const Move& move : kMoves) {
      const int next = cell + move.dx + move.dy * width;
      if (closed[next] || !grid.traversable(next)) continue;
      if (move.dx != 0 && move.dy != 0 &&
          (!grid.traversable(cell + move.dx) || !grid.traversable(cell + move.dy * width))) {
        continue;
      }
      const double step = move.length * resolution * 0.5 * (factor_here + grid.costFactor(next));
      const double g_next = g[cell] + step;
      if (g_next < g[next]) {
        g[next] = g_next;
        f[next] = g_next + heuristic(cx + move.dx, cy + move.dy);
        parent[next] = cell;
        open.pushOrDecrease(next);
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
