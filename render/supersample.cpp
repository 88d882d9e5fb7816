// Box filter for supersampling (see supersample.hpp). The 2 x 2 case, the
// default, has its own loop because it runs on every frame.

#include "render/supersample.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

namespace lookout::render {

namespace {

// Two pixels side by side in two rows: each 32-bit pixel is split into its
// even and odd bytes, spread over 16-bit lanes, so four pixels are summed
// channel by channel in two additions without overflow (4 * 255 < 65536).
void downsample2(const unsigned char* src, int width, int height, Image& out) {
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  const int out_h = height / 2;
  const int out_w = width / 2;
  constexpr std::uint32_t kEven = 0x00ff00ffu;
  for (int y = 0; y < out_h; ++y) {
    const unsigned char* r0 = src + static_cast<std::size_t>(2 * (out_h - 1 - y)) * stride;
    const unsigned char* r1 = r0 + stride;
    unsigned char* d = out.pixel(0, y);
    for (int x = 0; x < out_w; ++x) {
      std::uint32_t p[4];
      std::memcpy(&p[0], r0 + 8 * x, 8);
      std::memcpy(&p[2], r1 + 8 * x, 8);
      const std::uint32_t even = (p[0] & kEven) + (p[1] & kEven) + (p[2] & kEven) + (p[3] & kEven) + 0x00020002u;
      const std::uint32_t odd = ((p[0] >> 8) & kEven) + ((p[1] >> 8) & kEven) + ((p[2] >> 8) & kEven) +
                                ((p[3] >> 8) & kEven) + 0x00020002u;
      const std::uint32_t mean = ((even >> 2) & kEven) | (((odd >> 2) & kEven) << 8);
      std::memcpy(d + 4 * x, &mean, 4);
    }
  }
}

}  // namespace

void boxDownsampleFlip(const unsigned char* src, int width, int height, int k, Image& out) {
  if (k == 2) {
    downsample2(src, width, height, out);
    return;
  }
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  const int out_h = height / k;
  const int out_w = width / k;
  const unsigned n = static_cast<unsigned>(k * k);
  std::vector<unsigned> sum(static_cast<std::size_t>(out_w) * 4);
  for (int y = 0; y < out_h; ++y) {
    std::fill(sum.begin(), sum.end(), 0u);
    for (int j = 0; j < k; ++j) {
      const unsigned char* row = src + static_cast<std::size_t>(k * (out_h - 1 - y) + j) * stride;
      for (int x = 0; x < out_w; ++x) {
        for (int i = 0; i < k; ++i) {
          for (int c = 0; c < 4; ++c) sum[4 * x + c] += row[4 * (k * x + i) + c];
        }
      }
    }
    unsigned char* d = out.pixel(0, y);
    for (int i = 0; i < out_w * 4; ++i) d[i] = static_cast<unsigned char>((sum[i] + n / 2) / n);
  }
}

}  // namespace lookout::render
