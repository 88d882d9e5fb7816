// Box filter for supersampling (see supersample.hpp). The 2 x 2 case, the
// default, has its own loop because it runs on every frame.

#include "lookout/render/supersample.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace lookout::render {

namespace {

// Plain per-byte code on purpose: at -O2/-O3 the compiler vectorizes it,
// and it measured as fast as hand-written SSE2 and twice as fast as a
// 32-bit SWAR version.
void downsample2(const unsigned char* src, int width, int height, Image& out, int out_y0) {
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  const int out_h = height / 2;
  const int out_w = width / 2;
  for (int y = 0; y < out_h; ++y) {
    const unsigned char* r0 = src + static_cast<std::size_t>(2 * (out_h - 1 - y)) * stride;
    const unsigned char* r1 = r0 + stride;
    unsigned char* d = out.pixel(0, out_y0 + y);
    for (int x = 0; x < out_w; ++x) {
      const unsigned char* a = r0 + 8 * x;
      const unsigned char* b = r1 + 8 * x;
      for (int c = 0; c < 4; ++c) {
        d[4 * x + c] = static_cast<unsigned char>((a[c] + a[c + 4] + b[c] + b[c + 4] + 2) >> 2);
      }
    }
  }
}

}  // namespace

void boxDownsampleFlip(const unsigned char* src, int width, int height, int k, Image& out, int out_y0) {
  if (k == 2) {
    downsample2(src, width, height, out, out_y0);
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
    unsigned char* d = out.pixel(0, out_y0 + y);
    for (int i = 0; i < out_w * 4; ++i) d[i] = static_cast<unsigned char>((sum[i] + n / 2) / n);
  }
}

}  // namespace lookout::render
