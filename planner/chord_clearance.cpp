#include "lookout/planner/chord_clearance.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::planner {

bool chordKeepsClearance(const sim::DistanceField& field, const sim::Vec2& a, const sim::Vec2& b,
                         double clearance) {
  const double length = (b - a).norm();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / kChordSampleStep)));
  for (int i = 0; i <= samples; ++i) {
    if (!field.clearanceAtLeast(a + (b - a) * (static_cast<double>(i) / samples), clearance)) return false;
  }
  return true;
}

}  // namespace lookout::planner
