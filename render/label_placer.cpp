// Greedy label placement (see label_placer.hpp).

#include "lookout/render/label_placer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout::render {

namespace {

double overlapArea(const Box& a, const Box& b) {
  const double w = std::min(a.max.x(), b.max.x()) - std::max(a.min.x(), b.min.x());
  const double h = std::min(a.max.y(), b.max.y()) - std::max(a.min.y(), b.min.y());
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

bool within(const Box& inner, const Box& outer) {
  return inner.min.x() >= outer.min.x() && inner.min.y() >= outer.min.y() && inner.max.x() <= outer.max.x() &&
         inner.max.y() <= outer.max.y();
}

}  // namespace

void LabelPlacer::avoidPoint(const Vec2& p, double radius) {
  taken_.push_back({p - Vec2(radius, radius), p + Vec2(radius, radius)});
}

Box LabelPlacer::place(Canvas& canvas, const Vec2& anchor, double gap, const std::string& text, double size) {
  const TextExtent e = canvas.measure(text, size);
  const double w = e.width, h = e.ascent + e.descent;
  // Offsets of the box's centre from the anchor, in half sizes plus the gap.
  const double dx = 0.5 * w + gap, dy = 0.5 * h + gap;
  std::vector<Vec2> centres;
  for (double ring : {1.0, 2.2, 3.6}) {
    for (const Vec2& d : {Vec2(dx, 0), Vec2(-dx, 0), Vec2(0, -dy), Vec2(0, dy), Vec2(dx, -dy), Vec2(-dx, -dy),
                          Vec2(dx, dy), Vec2(-dx, dy)}) {
      centres.push_back(anchor + Vec2(d.x() + (ring - 1.0) * gap * (d.x() > 0 ? 1 : d.x() < 0 ? -1 : 0),
                                      d.y() + (ring - 1.0) * gap * 1.5 * (d.y() > 0 ? 1 : d.y() < 0 ? -1 : 0)));
    }
  }
  Box best;
  double best_overlap = std::numeric_limits<double>::infinity();
  bool best_inside = false;
  for (const Vec2& c : centres) {
    const Box box{c - Vec2(0.5 * w, 0.5 * h), c + Vec2(0.5 * w, 0.5 * h)};
    const bool inside = within(box, area_);
    double overlap = 0.0;
    for (const Box& t : taken_) overlap += overlapArea(box, t);
    if (inside && overlap == 0.0) {
      best = box;
      best_overlap = 0.0;
      best_inside = true;
      break;
    }
    if ((inside && !best_inside) || (inside == best_inside && overlap < best_overlap)) {
      best = box;
      best_overlap = overlap;
      best_inside = inside;
    }
  }
  taken_.push_back(best);
  return best;
}

}  // namespace lookout::render
