#pragma once
// Drawing primitives in output-image pixels (x right, y down), on the GL
// context that is current (see GlContext::beginFrame). Widths and sizes are in
// output pixels; the painter scales them for a supersampled buffer and adds
// smooth edges to filled shapes when the context draws one sample per pixel.

#include <vector>

#include "lookout/render/image.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::render {

class GlContext;

using sim::Vec2;

// Many line segments, each with its own colour, drawn in one call.
struct LineBatch {
  std::vector<float> xy;    // 4 floats per segment
  std::vector<float> rgba;  // 8 floats per segment (one colour per end)

  void add(const Vec2& a, const Vec2& b, const Color& c);
  void add(const Vec2& a, const Vec2& b, const Color& ca, const Color& cb);
  bool empty() const { return xy.empty(); }
  void clear() { xy.clear(); rgba.clear(); }
};

class Painter {
 public:
  explicit Painter(const GlContext& context);

  void line(const Vec2& a, const Vec2& b, double width, const Color& c) const;
  void polyline(const std::vector<Vec2>& points, double width, const Color& c, bool closed = false) const;
  void lines(const LineBatch& batch, double width) const;
  void circle(const Vec2& center, double radius, double width, const Color& c) const;
  void disc(const Vec2& center, double radius, const Color& c) const;
  // A shaft from `from` to `to` with a filled head of length head at `to`.
  void arrow(const Vec2& from, const Vec2& to, double width, double head, const Color& c) const;
  // Filled triangles, three points each, then an outline when edges are smoothed.
  void triangles(const std::vector<Vec2>& corners, const Color& c) const;
  void rect(const Vec2& min, const Vec2& max, const Color& c) const;

  // Segments in a circle of this radius (px): fine enough to look round.
  static int circleSegments(double radius);

 private:
  double scale_ = 1.0;
  bool smooth_edges_ = true;
};

}  // namespace lookout::render
