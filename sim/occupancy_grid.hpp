#pragma once
// The static map as an occupancy grid. Cell (0, 0) is the bottom-left cell: its
// lower-left corner is at origin(), and cx grows along +x, cy along +y (image
// rows are flipped when a ROS map is loaded).

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "lookout/sim/geometry.hpp"

namespace lookout::sim {

enum class Cell : std::uint8_t { Free = 0, Occupied = 1, Unknown = 2 };

using CellIndex = Eigen::Vector2i;

// The most cells a map grid may have: 2^26, 67 million, a 400 x 400 m floor
// at 5 cm. The distance field and the world built on a grid take about 26
// bytes a cell, so this bound keeps a run under about 2 GB; a larger map is
// refused, not allocated.
constexpr long long kMaxGridCells = 1LL << 26;

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(int width, int height, double resolution, Vec2 origin, Cell fill = Cell::Free);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  const Vec2& origin() const { return origin_; }
  double widthMeters() const { return width_ * resolution_; }
  double heightMeters() const { return height_ * resolution_; }

  bool inBounds(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  Cell at(int cx, int cy) const { return cells_[index(cx, cy)]; }
  void set(int cx, int cy, Cell cell) { cells_[index(cx, cy)] = cell; }

  // Occupied or unknown: what a sensor and a body cannot pass. Cells outside
  // the grid count as blocked.
  bool blocked(int cx, int cy) const {
    return !inBounds(cx, cy) || cells_[index(cx, cy)] != Cell::Free;
  }
  bool blockedAt(const Vec2& p) const;

  // The cell containing p (floor); may be out of bounds.
  CellIndex cellOf(const Vec2& p) const;
  Vec2 cellCenter(int cx, int cy) const;
  bool contains(const Vec2& p) const;

  const std::vector<Cell>& cells() const { return cells_; }
  int index(int cx, int cy) const { return cy * width_ + cx; }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.05;
  Vec2 origin_ = Vec2::Zero();
  std::vector<Cell> cells_;
};

}  // namespace lookout::sim
