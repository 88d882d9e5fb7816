// Inflated grid: per-cell traversability and cost factor, and the segment
// checks that the path shortcut uses. See inflated_grid.hpp for the safety margin.

#include "lookout/planner/global/inflated_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lookout/sim/programmer_error.hpp"

namespace lookout::planner {

namespace {

bool finiteNonNegative(double value) { return std::isfinite(value) && value >= 0.0; }

}  // namespace

InflatedGrid::InflatedGrid(const sim::DistanceField& field, const InflationConfig& config)
    : field_(&field), config_(config) {
  LOOKOUT_CHECK(finiteNonNegative(config.robot_radius), "the robot radius, " + std::to_string(config.robot_radius));
  LOOKOUT_CHECK(finiteNonNegative(config.cost_distance), "cost_distance, " + std::to_string(config.cost_distance));
  LOOKOUT_CHECK(finiteNonNegative(config.cost_weight), "cost_weight, " + std::to_string(config.cost_weight));

  const sim::OccupancyGrid& grid = field.grid();
  width_ = grid.width();
  height_ = grid.height();
  resolution_ = grid.resolution();
  LOOKOUT_CHECK(width_ <= 0 || height_ <= 0 || (std::isfinite(resolution_) && resolution_ > 0.0),
                "the grid's resolution must be > 0");
  const double r = config.robot_radius;
  safe_clearance_ = std::sqrt(r * r + 0.5 * resolution_ * resolution_);

  // One pass over the cells. The distance field gives the distance d between
  // cell centres; the clearance c of a centre to the nearest obstacle square lies
  // in [d - res / sqrt2, d - res / 2]. The exact (slower) clearance query is
  // made only when that bracket straddles the safe clearance; the cost factor
  // uses d - res / 2, exact along the axes and at most 0.21 cells high otherwise
  // (it only steers A*, the shortcut measures cost exactly).
  const double half_diagonal = resolution_ / std::sqrt(2.0);
  const std::size_t cells = static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_);
  traversable_.assign(cells, 0);
  cost_factor_.assign(cells, 1.0f);
  for (int cy = 0; cy < height_; ++cy) {
    for (int cx = 0; cx < width_; ++cx) {
      if (grid.blocked(cx, cy)) continue;
      const int i = index(cx, cy);
      const double to_edge =
          resolution_ * (std::min({cx, cy, width_ - 1 - cx, height_ - 1 - cy}) + 0.5);
      const double d = field.cellDistance(cx, cy);
      const double estimate = std::min(d - 0.5 * resolution_, to_edge);
      bool safe = std::min(d - half_diagonal, to_edge) >= safe_clearance_;
      if (!safe && estimate >= safe_clearance_) {
        safe = clearance(grid.cellCenter(cx, cy)) >= safe_clearance_;
      }
      traversable_[i] = safe ? 1 : 0;
      cost_factor_[i] = static_cast<float>(costFactorFor(estimate));
    }
  }
}

double InflatedGrid::clearance(const Vec2& p, sim::NearestSquareCache* walls) const {
  const double to_edge = distanceToEdge(p);
  if (!(to_edge > 0.0)) return 0.0;  // outside the grid, or NaN
  if (walls == nullptr) return std::min(field_->clearance(p), to_edge);
  LOOKOUT_CHECK(walls->field() == field_, "the wall look-ups are bound to another distance field");
  return std::min(walls->clearance(p), to_edge);
}

double InflatedGrid::distanceToEdge(const Vec2& p) const {
  const sim::OccupancyGrid& grid = field_->grid();
  const Vec2 from_low = p - grid.origin();
  return std::min({from_low.x(), from_low.y(), grid.widthMeters() - from_low.x(), grid.heightMeters() - from_low.y()});
}

bool InflatedGrid::clearanceAtLeast(const Vec2& p, double c) const {
  // min(field, edge) >= c exactly when both are; 0 outside the grid.
  const double to_edge = distanceToEdge(p);
  if (!(to_edge > 0.0)) return 0.0 >= c;
  return to_edge >= c && field_->clearanceAtLeast(p, c);
}

double InflatedGrid::costFactorAt(const Vec2& p, sim::NearestSquareCache* walls) const {
  // At cost_distance or more of clearance the factor is 1 exactly.
  if (config_.cost_distance > 0.0 && config_.cost_weight > 0.0 && distanceToEdge(p) >= config_.cost_distance &&
      field_->clearanceProvedAtLeast(p, config_.cost_distance)) {
    return 1.0;
  }
  return costFactorFor(clearance(p, walls));
}

double InflatedGrid::costFactorFor(double clearance) const {
  if (config_.cost_distance <= 0.0 || config_.cost_weight <= 0.0) return 1.0;
  const double shortfall = std::max(0.0, config_.cost_distance - clearance);
  return 1.0 + config_.cost_weight * shortfall / config_.cost_distance;
}

bool InflatedGrid::segmentIsSafe(const Vec2& a, const Vec2& b) const {
  const double length = (b - a).norm();
  if (!std::isfinite(length)) return false;
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / resolution_)));
  for (int k = 1; k <= pieces; ++k) {
    const Vec2 p = a + (b - a) * (static_cast<double>(k) / pieces);
    if (!clearanceAtLeast(p, safe_clearance_)) return false;
  }
  return true;
}

double InflatedGrid::segmentCost(const Vec2& a, const Vec2& b, sim::NearestSquareCache* walls) const {
  const double length = (b - a).norm();
  if (!std::isfinite(length)) return std::numeric_limits<double>::infinity();
  const int pieces = std::max(1, static_cast<int>(std::ceil(length / resolution_)));
  double factor_sum = 0.0;
  for (int k = 0; k < pieces; ++k) {
    const Vec2 mid = a + (b - a) * ((k + 0.5) / pieces);
    factor_sum += costFactorAt(mid, walls);
  }
  return length * factor_sum / pieces;
}

}  // namespace lookout::planner
