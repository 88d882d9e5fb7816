#pragma once
// An 8-bit RGBA image, top row first: what the renderer reads back, what the
// PNG writer and the video encoder take, and what text and panels are blended
// into on the CPU after read-back.

#include <cstdint>
#include <vector>

namespace lookout::render {

// A colour with components in [0, 1].
struct Color {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;

  Color withAlpha(float alpha) const { return {r, g, b, alpha}; }
};

// Mixes a (at s = 0) into b (at s = 1).
Color mix(const Color& a, const Color& b, double s);

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  bool operator==(const Rgba8& o) const { return r == o.r && g == o.g && b == o.b && a == o.a; }
};

Rgba8 toRgba8(const Color& c);

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes, row 0 at the top

  Image() = default;
  Image(int w, int h, const Color& fill = Color{1, 1, 1, 1});

  bool empty() const { return width == 0 || height == 0; }
  std::uint8_t* pixel(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const std::uint8_t* pixel(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
  Rgba8 at(int x, int y) const {
    const std::uint8_t* p = pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
};

// Blends colour c with coverage (0..1, multiplied by c.a) into pixel (x, y);
// pixels outside the image are ignored.
void blendPixel(Image& image, int x, int y, const Color& c, float coverage = 1.0f);

// Fills the rectangle [x0, x1) x [y0, y1) (clipped), blending by c.a.
void fillRect(Image& image, int x0, int y0, int x1, int y1, const Color& c);

// Largest per-channel difference between two pixels.
int channelDistance(const Rgba8& a, const Rgba8& b);

}  // namespace lookout::render
