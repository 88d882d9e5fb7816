// Candidate squares kept per cell.

#include "lookout/sim/nearest_square_cache.hpp"

#include <limits>

namespace lookout::sim {

void NearestSquareCache::rebind(const DistanceField* field) {
  if (field == field_) return;
  field_ = field;
  cells_.clear();
  squares_.clear();
}

DistanceField::SquareHit NearestSquareCache::nearestSquare(const Vec2& p) {
  const OccupancyGrid& grid = field_->grid();
  const CellIndex cell = grid.cellOf(p);
  if (!grid.inBounds(cell.x(), cell.y())) return {};  // as nearestSquare: not found
  const int index = grid.index(cell.x(), cell.y());
  auto found = cells_.find(index);
  if (found == cells_.end()) {
    field_->squareCandidates(cell, scratch_);
    if (squares_.size() + scratch_.size() > kMaxSquares) {
      cells_.clear();
      squares_.clear();
    }
    found = cells_.emplace(index, std::make_pair(static_cast<int>(squares_.size()),
                                                 static_cast<int>(scratch_.size())))
                .first;
    squares_.insert(squares_.end(), scratch_.begin(), scratch_.end());
  }
  return field_->nearestSquareAmong(p, squares_.data() + found->second.first, found->second.second);
}

double NearestSquareCache::clearance(const Vec2& p) {
  if (!field_->inFreeCell(p)) return 0.0;
  const DistanceField::SquareHit hit = nearestSquare(p);
  return hit.found ? hit.distance : std::numeric_limits<double>::infinity();
}

}  // namespace lookout::sim
