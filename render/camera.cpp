// Fit and follow cameras (see camera.hpp).

#include "lookout/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lookout::render {

Camera Camera::fit(const WorldBox& box, int width, int height, double margin_px) {
  if (!(box.width() > 0.0) || !(box.height() > 0.0)) {
    throw std::invalid_argument("camera fit: the box to show is empty");
  }
  const double usable_w = width - 2.0 * margin_px;
  const double usable_h = height - 2.0 * margin_px;
  if (!(usable_w > 0.0) || !(usable_h > 0.0)) {
    throw std::invalid_argument("camera fit: image " + std::to_string(width) + "x" + std::to_string(height) +
                                " too small for a margin of " + std::to_string(margin_px) + " px");
  }
  return fitRect(box, {margin_px, margin_px}, {width - margin_px, height - margin_px}, width, height);
}

Camera Camera::fitRect(const WorldBox& box, const sim::Vec2& rect_min, const sim::Vec2& rect_max, int width,
                       int height) {
  const sim::Vec2 size = rect_max - rect_min;
  if (!(box.width() > 0.0) || !(box.height() > 0.0) || !(size.x() > 0.0) || !(size.y() > 0.0)) {
    throw std::invalid_argument("camera fit: the box or the rectangle to fit it in is empty");
  }
  const double scale = std::min(size.x() / box.width(), size.y() / box.height());
  return Camera(box.center(), 0.5 * (rect_min + rect_max), scale, width, height);
}

Camera Camera::follow(const sim::Vec2& center, double extent, int width, int height) {
  if (!(extent > 0.0) || !std::isfinite(extent)) {
    throw std::invalid_argument("camera follow: extent must be positive");
  }
  if (width <= 0 || height <= 0) throw std::invalid_argument("camera follow: image size must be positive");
  return Camera(center, sim::Vec2(0.5 * width, 0.5 * height), std::min(width, height) / extent, width, height);
}

Camera Camera::at(const sim::Vec2& center, const sim::Vec2& center_px, double scale, int width, int height) {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument("camera: scale must be positive");
  return Camera(center, center_px, scale, width, height);
}

sim::Vec2 Camera::toPixel(const sim::Vec2& world) const {
  return {center_px_.x() + (world.x() - center_.x()) * scale_, center_px_.y() - (world.y() - center_.y()) * scale_};
}

sim::Vec2 Camera::toWorld(const sim::Vec2& pixel) const {
  return {center_.x() + (pixel.x() - center_px_.x()) / scale_, center_.y() - (pixel.y() - center_px_.y()) / scale_};
}

WorldBox Camera::visible() const {
  const sim::Vec2 top_left = toWorld({0.0, 0.0});
  const sim::Vec2 bottom_right = toWorld({static_cast<double>(width_), static_cast<double>(height_)});
  return {{top_left.x(), bottom_right.y()}, {bottom_right.x(), top_left.y()}};
}

}  // namespace lookout::render
