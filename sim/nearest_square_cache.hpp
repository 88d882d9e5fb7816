#pragma once
// DistanceField::nearestSquare with each cell's candidate squares kept: the
// first look-up in a cell finds the few obstacle squares that can be nearest
// to any of its points (DistanceField::squareCandidates), later ones in the
// cell read only those. The same answers bit for bit, for callers that look
// up the same cells over and over (the band planner's poses, evaluation
// after evaluation, cycle after cycle). Not shared between threads: each
// user keeps its own.

#include <unordered_map>
#include <utility>
#include <vector>

#include "lookout/sim/distance_field.hpp"

namespace lookout::sim {

class NearestSquareCache {
 public:
  // Bound to field, which must outlive it (rebind() for another).
  explicit NearestSquareCache(const DistanceField* field = nullptr) : field_(field) {}

  // Forgets the cells when field is another one.
  void rebind(const DistanceField* field);
  const DistanceField* field() const { return field_; }

  // field()->nearestSquare(p).
  DistanceField::SquareHit nearestSquare(const Vec2& p);
  // field()->clearance(p).
  double clearance(const Vec2& p);

  int cellsKept() const { return static_cast<int>(cells_.size()); }

 private:
  static constexpr std::size_t kMaxSquares = 1 << 20;  // then it starts afresh

  const DistanceField* field_;
  std::unordered_map<int, std::pair<int, int>> cells_;  // cell index -> range of squares_
  std::vector<CellIndex> squares_;
  std::vector<CellIndex> scratch_;
};

}  // namespace lookout::sim
