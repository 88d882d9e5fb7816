// The neighbour grid: a counting sort of the points by cell over their
// bounding box (cells grown when the box would need more than 4 per point,
// so that far-apart points cost no memory), then queries over the cells that
// a query's square touches.

#include "lookout/agents/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::agents {

void NeighbourGrid::build(const std::vector<Vec2>& points, double cell_size) {
  points_ = &points;
  cell_start_.clear();
  order_.clear();
  width_ = height_ = 0;
  if (points.empty()) return;

  // The bounding box, and cells no finer than 4 per point.
  Vec2 low = points.front();
  Vec2 high = points.front();
  for (const Vec2& p : points) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  const Vec2 extent = high - low;
  const double max_cells = 4.0 * static_cast<double>(points.size()) + 16.0;
  cell_size_ = std::max(cell_size, std::sqrt(extent.x() * extent.y() / max_cells));
  cell_size_ = std::max({cell_size_, extent.x() / max_cells, extent.y() / max_cells});
  origin_ = low;
  width_ = static_cast<int>(extent.x() / cell_size_) + 1;
  height_ = static_cast<int>(extent.y() / cell_size_) + 1;

  // Counting sort by cell; points keep their index order within a cell.
  auto cellOf = [&](const Vec2& p) {
    const int cx = std::min(width_ - 1, static_cast<int>((p.x() - origin_.x()) / cell_size_));
    const int cy = std::min(height_ - 1, static_cast<int>((p.y() - origin_.y()) / cell_size_));
    return cy * width_ + cx;
  };
  cell_start_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) + 1, 0);
  for (const Vec2& p : points) ++cell_start_[static_cast<std::size_t>(cellOf(p)) + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  order_.resize(points.size());
  std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    order_[static_cast<std::size_t>(next[static_cast<std::size_t>(cellOf(points[static_cast<std::size_t>(i)]))]++)] = i;
  }
}

void NeighbourGrid::within(const Vec2& p, double radius, std::vector<int>& out) const {
  out.clear();
  if (width_ == 0 || !(radius >= 0.0)) return;
  const std::vector<Vec2>& points = *points_;
  auto clampCell = [](double u, int size) {
    return static_cast<int>(std::clamp(std::floor(u), 0.0, static_cast<double>(size - 1)));
  };
  const int x0 = clampCell((p.x() - radius - origin_.x()) / cell_size_, width_);
  const int x1 = clampCell((p.x() + radius - origin_.x()) / cell_size_, width_);
  const int y0 = clampCell((p.y() - radius - origin_.y()) / cell_size_, height_);
  const int y1 = clampCell((p.y() + radius - origin_.y()) / cell_size_, height_);
  const double r2 = radius * radius;
  for (int cy = y0; cy <= y1; ++cy) {
    for (int cx = x0; cx <= x1; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(cx);
      for (int s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
        const int i = order_[static_cast<std::size_t>(s)];
        if ((points[static_cast<std::size_t>(i)] - p).squaredNorm() <= r2) out.push_back(i);
      }
    }
  }
  std::sort(out.begin(), out.end());
}

}  // namespace lookout::agents
