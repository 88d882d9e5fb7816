// A* on the inflated grid: 8-connected, no cut corners, octile heuristic. The
// open set is a binary heap of cell indices keyed by the nodes' f and g, with
// each cell's heap slot kept so that a cheaper path to an open cell moves it
// up in place (decrease-key) instead of adding a duplicate.

#include "lookout/planner/global/grid_search.hpp"

#include <algorithm>
#include <cmath>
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

}  // namespace

// A new generation makes every node unvisited; on wrap-around (after 4e9
// searches) the stamps are cleared once.
void GridSearch::beginSearch(std::size_t cells) {
  if (nodes_.size() != cells) {
    nodes_.assign(cells, Node{0.0, 0.0, -1, -1, 0, false});
    generation_ = 0;
  }
  if (++generation_ == 0) {
    for (Node& n : nodes_) n.generation = 0;
    generation_ = 1;
  }
  heap_.clear();
}

GridSearch::Node& GridSearch::node(int cell) {
  Node& n = nodes_[static_cast<std::size_t>(cell)];
  if (n.generation != generation_) {
    const double infinity = std::numeric_limits<double>::infinity();
    n = Node{infinity, infinity, -1, -1, generation_, false};
  }
  return n;
}

// Smallest f first; equal f: the larger g (the deeper node). Both cells are
// of this search (they are on the heap).
bool GridSearch::before(int a, int b) const {
  const Node& na = nodes_[static_cast<std::size_t>(a)];
  const Node& nb = nodes_[static_cast<std::size_t>(b)];
  if (na.f != nb.f) return na.f < nb.f;
  return na.g > nb.g;
}

void GridSearch::place(int slot, int cell) {
  heap_[static_cast<std::size_t>(slot)] = cell;
  nodes_[static_cast<std::size_t>(cell)].slot = slot;
}

// Adds the cell, or moves it up after its f dropped.
void GridSearch::pushOrDecrease(int cell) {
  Node& n = nodes_[static_cast<std::size_t>(cell)];
  if (n.slot < 0) {
    n.slot = static_cast<int>(heap_.size());
    heap_.push_back(cell);
  }
  siftUp(n.slot);
}

int GridSearch::pop() {
  const int top = heap_.front();
  nodes_[static_cast<std::size_t>(top)].slot = -1;
  const int last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) {
    place(0, last);
    siftDown(0);
  }
  return top;
}

void GridSearch::siftUp(int slot) {
  const int cell = heap_[static_cast<std::size_t>(slot)];
  while (slot > 0) {
    const int parent = (slot - 1) / 2;
    if (!before(cell, heap_[static_cast<std::size_t>(parent)])) break;
    place(slot, heap_[static_cast<std::size_t>(parent)]);
    slot = parent;
  }
  place(slot, cell);
}

void GridSearch::siftDown(int slot) {
  const int cell = heap_[static_cast<std::size_t>(slot)];
  const int size = static_cast<int>(heap_.size());
  for (;;) {
    int child = 2 * slot + 1;
    if (child >= size) break;
    if (child + 1 < size &&
        before(heap_[static_cast<std::size_t>(child) + 1], heap_[static_cast<std::size_t>(child)])) {
      ++child;
    }
    if (!before(heap_[static_cast<std::size_t>(child)], cell)) break;
    place(slot, heap_[static_cast<std::size_t>(child)]);
    slot = child;
  }
  place(slot, cell);
}

GridSearchResult GridSearch::search(const InflatedGrid& grid, int start, int goal) {
  beginSearch(static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()));
  GridSearchResult result;
  const int width = grid.width();
  const double resolution = grid.resolution();
  const int goal_x = goal % width;
  const int goal_y = goal / width;

  // Octile distance to the goal, in metres: the cost of the best obstacle-free
  // path. Without a goal (searchAll) zero: Dijkstra.
  auto heuristic = [&](int cx, int cy) {
    if (goal < 0) return 0.0;
    const int dx = std::abs(cx - goal_x);
    const int dy = std::abs(cy - goal_y);
    return resolution * (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
  };

  Node& first = node(start);
  first.g = 0.0;
  first.f = heuristic(start % width, start / width);
  pushOrDecrease(start);
  while (!heap_.empty()) {
    const int cell = pop();
    Node& here = nodes_[static_cast<std::size_t>(cell)];
    here.closed = true;
    ++result.expanded;
    if (cell == goal) break;

    // Relax the eight neighbours; a diagonal needs both side cells free. A
    // traversable cell is never on the border, so no bounds checks are needed.
    const double factor_here = grid.costFactor(cell);
    const double g_here = here.g;
    const int cx = cell % width;
    const int cy = cell / width;
    for (const Move& move : kMoves) {
      const int next = cell + move.dx + move.dy * width;
      if (!grid.traversable(next)) continue;
      Node& there = node(next);
      if (there.closed) continue;
      if (move.dx != 0 && move.dy != 0 &&
          (!grid.traversable(cell + move.dx) || !grid.traversable(cell + move.dy * width))) {
        continue;
      }
      const double step = move.length * resolution * 0.5 * (factor_here + grid.costFactor(next));
      const double g_next = g_here + step;
      if (g_next < there.g) {
        there.g = g_next;
        there.f = g_next + heuristic(cx + move.dx, cy + move.dy);
        there.parent = cell;
        pushOrDecrease(next);
      }
    }
  }

  if (goal < 0) return result;
  GridSearchResult path = pathTo(goal);
  if (!path.found) return result;
  std::reverse(path.cells.begin(), path.cells.end());
  path.expanded = result.expanded;
  return path;
}

int GridSearch::searchAll(const InflatedGrid& grid, int source) {
  return search(grid, source, -1).expanded;
}

GridSearchResult GridSearch::pathTo(int cell) const {
  GridSearchResult result;
  const Node& n = nodes_[static_cast<std::size_t>(cell)];
  if (n.generation != generation_ || !n.closed) return result;
  result.found = true;
  result.cost = n.g;
  for (int c = cell; c != -1; c = nodes_[static_cast<std::size_t>(c)].parent) result.cells.push_back(c);
  return result;
}

GridSearchResult searchGrid(const InflatedGrid& grid, int start, int goal) {
  GridSearch search;
  return search.search(grid, start, goal);
}

}  // namespace lookout::planner
