// The obstacle squares that can be nearest to some point of a cell.
//
// nearestSquare(p) keeps the first square, in a fixed order that depends on
// p's cell c only, whose computed squared distance is strictly the least:
// the stored nearest obstacles of the 3 x 3 cells around c, then column c.x's
// nearest obstacle above and below row c.y, then columns c.x + 1, c.x - 1,
// c.x + 2, ... the same way. Its tests that skip a column or end the scan
// only leave out squares that cannot be strictly nearer (their horizontal
// gap alone is at least the best: exact, as the gaps are a double less a
// whole number). So its answer is the first least square of that whole
// sequence, and any subsequence holding every square that can be least for
// some point of the cell gives the same answer, bit for bit.
//
// A square S can be least at a point u of the cell only if
// mindist(cell, S) <= maxdist(cell, R) for every square R: at u,
// |u S| <= |u R| <= maxdist(cell, R). Both sides are whole numbers when
// squared (unit squares on the grid, distances between their corners and
// faces), so the test is exact; rounding in the computed distances (a
// relative 1e-16) cannot cross a whole number below 2^50. With B the least
// maxdist over the squares seen, the scan stops at the first column whose
// gap to the cell alone exceeds B.

#include <algorithm>
#include <cstdint>
#include <limits>

#include "lookout/sim/distance_field.hpp"

namespace lookout::sim {

namespace {

// Squared gap between the unit intervals [a, a + 1] and [b, b + 1].
std::int64_t gap2(int a, int b) {
  const std::int64_t g = std::max<std::int64_t>(0, std::int64_t(a > b ? a - b : b - a) - 1);
  return g * g;
}

// Squared gap between the point coordinate x and [b, b + 1].
std::int64_t pointGap2(int x, int b) {
  const std::int64_t g = x < b ? b - x : (x > b + 1 ? x - b - 1 : 0);
  return g * g;
}

}  // namespace

void DistanceField::squareCandidates(const CellIndex& c, std::vector<CellIndex>& out) const {
  out.clear();
  if (!grid_.inBounds(c.x(), c.y())) return;
  const int w = grid_.width();
  std::int64_t bound = std::numeric_limits<std::int64_t>::max();  // B^2
  auto add = [&](int ox, int oy) {
    // A square nearer than B nowhere in the cell is no candidate, and its
    // farthest distance is no less than its nearest: it cannot lower B.
    if (gap2(c.x(), ox) + gap2(c.y(), oy) > bound) return;
    // A square seen before cannot win again (strictly nearer only).
    for (const CellIndex& o : out) {
      if (o.x() == ox && o.y() == oy) return;
    }
    out.push_back({ox, oy});
    // The farthest point of the cell from the square is one of its corners.
    std::int64_t far = 0;
    for (int x : {c.x(), c.x() + 1}) {
      for (int y : {c.y(), c.y() + 1}) far = std::max(far, pointGap2(x, ox) + pointGap2(y, oy));
    }
    bound = std::min(bound, far);
  };
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      if (!grid_.inBounds(c.x() + dx, c.y() + dy)) continue;
      const int i = nearest_[grid_.index(c.x() + dx, c.y() + dy)];
      if (i >= 0) add(i % w, i / w);
    }
  }
  if (out.empty()) return;  // no obstacle in the grid
  auto addColumn = [&](int ox) {
    const int i = grid_.index(ox, c.y());
    if (above_[i] >= 0) add(ox, above_[i]);
    if (below_[i] >= 0) add(ox, below_[i]);
  };
  addColumn(c.x());
  for (int k = 1;; ++k) {
    const std::int64_t gap = std::int64_t(k - 1) * (k - 1);  // columns c.x +- k, from the cell
    if (gap > bound) break;
    const int right = c.x() + k;
    const int left = c.x() - k;
    if (right >= w && left < 0) break;
    if (right < w) addColumn(right);
    if (left >= 0) addColumn(left);
  }
  // B has shrunk since some were added: only the squares that can be least
  // somewhere in the cell, in their order.
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](const CellIndex& o) { return gap2(c.x(), o.x()) + gap2(c.y(), o.y()) > bound; }),
            out.end());
}

}  // namespace lookout::sim
