#pragma once
// Labels on a figure that overlap nothing placed before them: each label
// tries positions around its anchor (right, left, above, below, then the
// diagonals, then farther out) and takes the first that stays inside the
// area and clear of every earlier label and marker.

#include <string>
#include <vector>

#include "lookout/render/canvas.hpp"

namespace lookout::render {

class LabelPlacer {
 public:
  explicit LabelPlacer(const Box& area) : area_(area) {}

  // A marker of this radius at p that labels must leave clear.
  void avoidPoint(const Vec2& p, double radius);
  void avoid(const Box& box) { taken_.push_back(box); }
  // The box the text takes, `gap` from the anchor. When no position is
  // clear, the one that overlaps least (it never leaves the area when the
  // label fits in it).
  Box place(Canvas& canvas, const Vec2& anchor, double gap, const std::string& text, double size);

  const std::vector<Box>& taken() const { return taken_; }

 private:
  Box area_;
  std::vector<Box> taken_;
};

}  // namespace lookout::render
