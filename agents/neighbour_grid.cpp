// The neighbour grid: a counting sort of the points by cell over their
// bounding box (cells grown when the box would need more than 4 per point,
// so that far-apart points cost no memory), then queries over the cells that
// the query's disc touches. The points are copied in cell order, so that a
// run of cells along a row is one contiguous run of points (a query reads
// them in order instead of jumping through the caller's array), and each
// row is cut to the x-range the disc spans at that row.

#include "lookout/agents/neighbour_grid.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::agents {

void NeighbourGrid::build(const std::vector<Vec2>& points, double cell_size) {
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
  sorted_.resize(points.size());
  next_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::size_t slot = static_cast<std::size_t>(next_[static_cast<std::size_t>(cellOf(points[i]))]++);
    order_[slot] = static_cast<int>(i);
    sorted_[slot] = points[i];
  }
}

void NeighbourGrid::within(const Vec2& p, double radius, std::vector<int>& out) const {
  withinAnyOrder(p, radius, out);
  std::sort(out.begin(), out.end());
}

void NeighbourGrid::withinAnyOrder(const Vec2& p, double radius, std::vector<int>& out) const {
  out.clear();
  if (width_ == 0 || !(radius >= 0.0)) return;
  auto clampCell = [](double u, int size) {
    return static_cast<int>(std::clamp(std::floor(u), 0.0, static_cast<double>(size - 1)));
  };
  // In cell units. The row's gap and the x half-width are widened by
  // kMargin cells: a point's cell comes from its own rounded division, and
  // a point on the circle must not be lost to that rounding.
  constexpr double kMargin = 1e-6;
  const Vec2 u = (p - origin_) / cell_size_;
  const double r = radius / cell_size_;
  const int y0 = clampCell(u.y() - r, height_);
  const int y1 = clampCell(u.y() + r, height_);
  // The runs of points, one per row, and their total: out is sized once.
  rows_.clear();
  std::size_t total = 0;
  for (int cy = y0; cy <= y1; ++cy) {
    const double gap = std::max({0.0, cy - u.y(), u.y() - (cy + 1)}) - kMargin;
    const double half = std::sqrt(std::max(0.0, r * r - (gap > 0.0 ? gap * gap : 0.0))) + kMargin;
    const std::size_t row = static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_);
    const int first = cell_start_[row + static_cast<std::size_t>(clampCell(u.x() - half, width_))];
    const int last = cell_start_[row + static_cast<std::size_t>(clampCell(u.x() + half, width_)) + 1];
    rows_.emplace_back(first, last);
    total += static_cast<std::size_t>(last - first);
  }
  // Branch-free: about half the candidates are kept, in no pattern that a
  // branch predictor could learn, so each one is written and kept or not.
  out.resize(total);
  const double r2 = radius * radius;
  std::size_t kept = 0;
  for (const auto& [first, last] : rows_) {
    for (int s = first; s < last; ++s) {
      out[kept] = order_[static_cast<std::size_t>(s)];
      kept += (sorted_[static_cast<std::size_t>(s)] - p).squaredNorm() <= r2 ? 1 : 0;
    }
  }
  out.resize(kept);
}

}  // namespace lookout::agents
