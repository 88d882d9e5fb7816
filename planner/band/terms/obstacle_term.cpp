// Static clearance from the distance field.

#include "lookout/planner/band/terms/obstacle_term.hpp"

#include <cmath>

#include "lookout/planner/band/term_fields.hpp"

namespace lookout::planner {

namespace {

// field.cellDistance(cell) > reach (cell in the grid), the same answer, but
// from the whole-cell offset to the nearest obstacle, squared: hypot only
// when the squared test is within a relative 1e-9 of the reach, where
// rounding could decide.
bool beyondReach(const sim::DistanceField& field, const sim::CellIndex& cell, double reach) {
  const sim::CellIndex o = field.nearestObstacle(cell.x(), cell.y());
  if (o.x() < 0) return true;  // no obstacle: cellDistance is infinite
  const double dx = o.x() - cell.x();
  const double dy = o.y() - cell.y();
  const double resolution = field.grid().resolution();
  const double squared = resolution * resolution * (dx * dx + dy * dy);
  const double reach_squared = reach * reach;
  if (squared > reach_squared * (1.0 + 1e-9)) return true;
  if (squared < reach_squared * (1.0 - 1e-9)) return false;
  return field.cellDistance(cell.x(), cell.y()) > reach;
}

}  // namespace

const sim::FieldListOf<ObstacleTermConfig>& obstacleTermFields() {
  static const sim::FieldListOf<ObstacleTermConfig> list = [] {
    FieldListOf<ObstacleTermConfig> l("Clearance from the static map (the distance field).");
    clearanceFields(l, "wall");
    return l;
  }();
  return list;
}

double ObstacleTerm::compute(const PlanningScene& scene, const Band& band, const BandCache&,
                             BandGradient& grad) const {
  if (scene.field == nullptr) return 0.0;
  const sim::OccupancyGrid& grid = scene.field->grid();
  // The clearance is at least the cell-centre distance less a cell diagonal:
  // beyond reach of both penalties, the exact (dearer) lookup is skipped.
  const double reach = scene.robot_radius + std::max(config_.min_distance, config_.inflation_distance) +
                       std::sqrt(2.0) * grid.resolution();
  double cost = 0.0;
  for (int k = 1; k < band.size(); ++k) {
    const Vec2 p = band.poses[k].position();
    const sim::CellIndex cell = grid.cellOf(p);
    if (grid.inBounds(cell.x(), cell.y()) && beyondReach(*scene.field, cell, reach)) continue;
    const sim::DistanceField::SquareHit hit =
        scene.walls != nullptr ? scene.walls->nearestSquare(p) : scene.field->nearestSquare(p);
    if (!hit.found) continue;  // outside the grid, or no obstacle at all
    const double d = hit.distance - scene.robot_radius;
    const double near = excessAbove(config_.min_distance - d, 0.0);
    const double inflated = excessAbove(config_.inflation_distance - d, 0.0);
    if (near == 0.0 && inflated == 0.0) continue;
    cost += config_.weight * near * near + config_.inflation_weight * inflated * inflated;
    // d cost / d clearance, times the clearance's gradient (away from the nearest point).
    const double dc_dd = -2.0 * (config_.weight * near + config_.inflation_weight * inflated);
    const Vec2 away = p - hit.closest;
    const double norm = away.norm();
    if (norm > 1e-12) {
      grad.x[k] += dc_dd * away.x() / norm;
      grad.y[k] += dc_dd * away.y() / norm;
    }
  }
  return cost;
}

}  // namespace lookout::planner
