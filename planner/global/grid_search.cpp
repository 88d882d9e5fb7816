// A* on the inflated grid: 8-connected, no cut corners, octile heuristic. The
// open set is a binary heap of (f, g, cell) entries, with each cell's heap
// slot kept so that a cheaper path to an open cell moves it up in place
// (decrease-key) instead of adding a duplicate.

#include "lookout/planner/global/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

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

// n zeroed objects from the system; for a large n fresh pages, mapped only
// when first written.
template <typename T>
T* zeroed(std::size_t n) {
  void* p = std::calloc(n, sizeof(T));
  if (p == nullptr) throw std::bad_alloc();
  return static_cast<T*>(p);
}

// Smallest f first; equal f: the larger g (the deeper node). Without the
// heuristic f is g, and equal f means equal g.
template <bool kToGoal>
bool before(double fa, double ga, double fb, double gb) {
  if (!kToGoal) return fa < fb;
  if (fa != fb) return fa < fb;
  return ga > gb;
}

}  // namespace

// A new generation makes every node unvisited; on wrap-around (after 4e9
// searches) the stamps are cleared once.
void GridSearch::beginSearch(const InflatedGrid& grid) {
  const std::size_t cells = static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height());
  width_ = grid.width();
  if (cells_ != cells || !nodes_) {
    nodes_.reset(zeroed<Node>(std::max<std::size_t>(cells, 1)));
    parent_.reset(zeroed<std::uint8_t>(std::max<std::size_t>(cells, 1)));
    cells_ = cells;
    generation_ = 0;
  }
  if (++generation_ == 0) {
    for (std::size_t i = 0; i < cells_; ++i) nodes_[i].generation = 0;
    generation_ = 1;
  }
  heap_.clear();
}

GridSearch::Node& GridSearch::node(int cell) {
  Node& n = nodes_[static_cast<std::size_t>(cell)];
  if (n.generation != generation_) n = Node{std::numeric_limits<double>::infinity(), kNotOpen, generation_};
  return n;
}

void GridSearch::place(std::size_t slot, const Open& entry) {
  heap_[slot] = entry;
  nodes_[static_cast<std::size_t>(entry.cell)].slot = static_cast<std::int32_t>(slot);
}

// Adds the cell, or moves it up after its f dropped.
template <bool kToGoal>
void GridSearch::pushOrDecrease(const Open& entry) {
  const std::int32_t slot = nodes_[static_cast<std::size_t>(entry.cell)].slot;
  if (slot < 0) {
    heap_.push_back(entry);
    siftUp<kToGoal>(heap_.size() - 1, entry);
  } else {
    siftUp<kToGoal>(static_cast<std::size_t>(slot), entry);
  }
}

template <bool kToGoal>
int GridSearch::pop() {
  const int top = heap_.front().cell;
  nodes_[static_cast<std::size_t>(top)].slot = kClosed;
  const Open last = heap_.back();
  heap_.pop_back();
  if (!heap_.empty()) siftDown<kToGoal>(0, last);
  return top;
}

template <bool kToGoal>
void GridSearch::siftUp(std::size_t slot, const Open& entry) {
  while (slot > 0) {
    const std::size_t parent = (slot - 1) / 2;
    const Open& above = heap_[parent];
    if (!before<kToGoal>(entry.f, entry.g, above.f, above.g)) break;
    place(slot, above);
    slot = parent;
  }
  place(slot, entry);
}

template <bool kToGoal>
void GridSearch::siftDown(std::size_t slot, const Open& entry) {
  const std::size_t size = heap_.size();
  for (;;) {
    std::size_t child = 2 * slot + 1;
    if (child >= size) break;
    if (child + 1 < size && before<kToGoal>(heap_[child + 1].f, heap_[child + 1].g, heap_[child].f, heap_[child].g)) {
      ++child;
    }
    const Open& below = heap_[child];
    if (!before<kToGoal>(below.f, below.g, entry.f, entry.g)) break;
    place(slot, below);
    slot = child;
  }
  place(slot, entry);
}

// Dijkstra (kToGoal false, goal -1) keys every cell by f = g + 0 = g, so
// "f first, then the larger g" is "g first" there: the same order with one
// comparison.
template <bool kToGoal>
int GridSearch::expand(const InflatedGrid& grid, int start, int goal) {
  beginSearch(grid);
  const int width = grid.width();
  const double resolution = grid.resolution();
  const int goal_x = kToGoal ? goal % width : 0;
  const int goal_y = kToGoal ? goal / width : 0;
  const std::uint32_t generation = generation_;
  Node* const nodes = nodes_.get();
  std::uint8_t* const parents = parent_.get();

  // Octile distance to the goal, in metres: the cost of the best obstacle-free
  // path. Without a goal (searchAll) zero: Dijkstra.
  auto heuristic = [&](int cx, int cy) {
    if (!kToGoal) return 0.0;
    const int dx = std::abs(cx - goal_x);
    const int dy = std::abs(cy - goal_y);
    return resolution * (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
  };

  node(start).g = 0.0;
  parents[static_cast<std::size_t>(start)] = kNoParent;
  pushOrDecrease<kToGoal>(Open{heuristic(start % width, start / width), 0.0, start});
  int expanded = 0;
  while (!heap_.empty()) {
    const int cell = pop<kToGoal>();
    ++expanded;
    if (kToGoal && cell == goal) break;

    // Relax the eight neighbours; a diagonal needs both side cells free. A
    // traversable cell is never on the border, so no bounds checks are needed.
    const double factor_here = grid.costFactor(cell);
    const double g_here = nodes[static_cast<std::size_t>(cell)].g;
    const int cx = cell % width;
    const int cy = cell / width;
    for (std::uint8_t k = 0; k < 8; ++k) {
      const Move& move = kMoves[k];
      const int next = cell + move.dx + move.dy * width;
      if (!grid.traversable(next)) continue;
      Node& there = nodes[static_cast<std::size_t>(next)];
      if (there.generation != generation) there = Node{std::numeric_limits<double>::infinity(), kNotOpen, generation};
      if (there.slot == kClosed) continue;
      if (move.dx != 0 && move.dy != 0 &&
          (!grid.traversable(cell + move.dx) || !grid.traversable(cell + move.dy * width))) {
        continue;
      }
      const double step = move.length * resolution * 0.5 * (factor_here + grid.costFactor(next));
      const double g_next = g_here + step;
      if (g_next < there.g) {
        there.g = g_next;
        parents[static_cast<std::size_t>(next)] = k;
        pushOrDecrease<kToGoal>(Open{g_next + heuristic(cx + move.dx, cy + move.dy), g_next, next});
      }
    }
  }
  return expanded;
}

GridSearchResult GridSearch::search(const InflatedGrid& grid, int start, int goal) {
  if (goal < 0) {
    GridSearchResult result;
    result.expanded = expand<false>(grid, start, goal);
    return result;
  }
  const int expanded = expand<true>(grid, start, goal);
  GridSearchResult path = pathTo(goal);
  if (!path.found) {
    GridSearchResult none;
    none.expanded = expanded;
    return none;
  }
  std::reverse(path.cells.begin(), path.cells.end());
  path.expanded = expanded;
  return path;
}

int GridSearch::searchAll(const InflatedGrid& grid, int source) { return expand<false>(grid, source, -1); }

GridSearchResult GridSearch::pathTo(int cell) const {
  GridSearchResult result;
  if (!nodes_ || static_cast<std::size_t>(cell) >= cells_) return result;
  const Node& n = nodes_[static_cast<std::size_t>(cell)];
  if (n.generation != generation_ || n.slot != kClosed) return result;
  result.found = true;
  result.cost = n.g;
  for (int c = cell;;) {
    result.cells.push_back(c);
    const std::uint8_t k = parent_[static_cast<std::size_t>(c)];
    if (k == kNoParent) break;
    c -= kMoves[k].dx + kMoves[k].dy * width_;
  }
  return result;
}

GridSearchResult searchGrid(const InflatedGrid& grid, int start, int goal) {
  GridSearch search;
  return search.search(grid, start, goal);
}

}  // namespace lookout::planner
