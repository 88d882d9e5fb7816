// Small CPU-side helpers on RGBA images (see image.hpp).

#include "lookout/render/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace lookout::render {

Color mix(const Color& a, const Color& b, double s) {
  const float t = static_cast<float>(std::clamp(s, 0.0, 1.0));
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t, a.a + (b.a - a.a) * t};
}

static std::uint8_t toByte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

Rgba8 toRgba8(const Color& c) { return {toByte(c.r), toByte(c.g), toByte(c.b), toByte(c.a)}; }

Image::Image(int w, int h, const Color& fill) : width(w), height(h) {
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  const Rgba8 p = toRgba8(fill);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = p.r;
    rgba[i + 1] = p.g;
    rgba[i + 2] = p.b;
    rgba[i + 3] = p.a;
  }
}

void blendPixel(Image& image, int x, int y, const Color& c, float coverage) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  const float alpha = std::clamp(coverage * c.a, 0.0f, 1.0f);
  if (alpha <= 0.0f) return;
  std::uint8_t* p = image.pixel(x, y);
  const float src[3] = {c.r * 255.0f, c.g * 255.0f, c.b * 255.0f};
  for (int k = 0; k < 3; ++k) {
    p[k] = static_cast<std::uint8_t>(std::lround(p[k] + (src[k] - p[k]) * alpha));
  }
  p[3] = static_cast<std::uint8_t>(std::lround(p[3] + (255.0f - p[3]) * alpha));
}

void fillRect(Image& image, int x0, int y0, int x1, int y1, const Color& c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, image.width);
  y1 = std::min(y1, image.height);
  // Integer blending: one rectangle can be a good part of the frame.
  const Rgba8 src = toRgba8(c);
  const int alpha = static_cast<int>(std::lround(std::clamp(c.a, 0.0f, 1.0f) * 256.0f));
  const int channels[4] = {src.r, src.g, src.b, 255};
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* p = x1 > x0 ? image.pixel(x0, y) : nullptr;
    for (int x = x0; x < x1; ++x, p += 4) {
      for (int k = 0; k < 4; ++k) p[k] = static_cast<std::uint8_t>(p[k] + (((channels[k] - p[k]) * alpha) >> 8));
    }
  }
}

int channelDistance(const Rgba8& a, const Rgba8& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}

}  // namespace lookout::render
