#pragma once
// World metres to image pixels. The image has x to the right and y down,
// (0, 0) its top-left corner, so pixel (i, j) covers [i, i+1) x [j, j+1);
// the world has y up. Scale is the same on both axes.

#include "lookout/sim/geometry.hpp"

namespace lookout::render {

struct WorldBox {
  sim::Vec2 min = sim::Vec2::Zero();
  sim::Vec2 max = sim::Vec2::Zero();

  double width() const { return max.x() - min.x(); }
  double height() const { return max.y() - min.y(); }
  sim::Vec2 center() const { return 0.5 * (min + max); }
};

class Camera {
 public:
  Camera() = default;

  // The whole box, centred, with margin_px pixels left free on every side.
  // Throws std::invalid_argument on an empty box or an image too small.
  static Camera fit(const WorldBox& box, int width, int height, double margin_px);
  // The whole box, centred in the pixel rectangle [rect_min, rect_max] of a
  // width x height image (for plots, whose data area is not the whole image).
  static Camera fitRect(const WorldBox& box, const sim::Vec2& rect_min, const sim::Vec2& rect_max, int width,
                        int height);
  // Centred on `center`, `extent` metres across the narrower image side.
  static Camera follow(const sim::Vec2& center, double extent, int width, int height);

  // World point `center` shown at pixel center_px, scale px per metre.
  static Camera at(const sim::Vec2& center, const sim::Vec2& center_px, double scale, int width, int height);

  sim::Vec2 toPixel(const sim::Vec2& world) const;
  sim::Vec2 toWorld(const sim::Vec2& pixel) const;
  double pixelsPerMeter() const { return scale_; }
  const sim::Vec2& center() const { return center_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The world rectangle the image shows.
  WorldBox visible() const;

  bool operator==(const Camera& o) const {
    return scale_ == o.scale_ && center_ == o.center_ && center_px_ == o.center_px_ && width_ == o.width_ &&
           height_ == o.height_;
  }
  bool operator!=(const Camera& o) const { return !(*this == o); }

 private:
  Camera(const sim::Vec2& center, const sim::Vec2& center_px, double scale, int width, int height)
      : center_(center), center_px_(center_px), scale_(scale), width_(width), height_(height) {}
  sim::Vec2 center_ = sim::Vec2::Zero();     // world point shown at center_px_
  sim::Vec2 center_px_ = sim::Vec2::Zero();  // the image centre, except for fitRect
  double scale_ = 1.0;                    // px per m
  int width_ = 1;
  int height_ = 1;
};

}  // namespace lookout::render
