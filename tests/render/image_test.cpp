// CPU image helpers, colour scale and the supersampling box filter.

#include <gtest/gtest.h>

#include <cmath>

#include "lookout/render/colormap.hpp"
#include "lookout/render/image.hpp"
#include "lookout/render/supersample.hpp"

namespace lookout::render {
namespace {

TEST(ImageTest, BlendPixelMixesByAlpha) {
  // White under 50 % black: 255 + (0 - 255) * 0.5 = 127.5, rounded to 128.
  Image image(2, 2, Color{1, 1, 1, 1});
  blendPixel(image, 1, 0, Color{0, 0, 0, 0.5f});
  EXPECT_EQ(image.at(1, 0), (Rgba8{128, 128, 128, 255}));
  EXPECT_EQ(image.at(0, 0), (Rgba8{255, 255, 255, 255}));
  blendPixel(image, 5, 5, Color{0, 0, 0, 1});  // outside: ignored, no crash
}

TEST(ImageTest, FillRectIsClippedAndHalfOpen) {
  Image image(4, 3, Color{0, 0, 0, 1});
  fillRect(image, 2, -5, 10, 2, Color{1, 0, 0, 1});  // x 2..3, y 0..1
  EXPECT_EQ(image.at(2, 0), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(image.at(3, 1), (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(image.at(1, 0), (Rgba8{0, 0, 0, 255}));
  EXPECT_EQ(image.at(2, 2), (Rgba8{0, 0, 0, 255}));
}

TEST(ColormapTest, TimeIsViridisAndPrintsInGrey) {
  // The ends and the middle are viridis' own samples (matplotlib):
  // 0 -> (0.267, 0.005, 0.329) dark purple, 0.5 -> (0.128, 0.567, 0.551),
  // 1 -> (0.993, 0.906, 0.144) yellow.
  EXPECT_EQ(toRgba8(timeColor(0.0)), (Rgba8{68, 1, 84, 255}));
  EXPECT_EQ(toRgba8(timeColor(0.5)), (Rgba8{33, 145, 140, 255}));
  EXPECT_EQ(toRgba8(timeColor(1.0)), (Rgba8{253, 231, 37, 255}));
  // Grey print: the luminance rises all the way, so earlier is always darker.
  double last = -1.0;
  for (int k = 0; k <= 100; ++k) {
    const double y = luminance(timeColor(k / 100.0));
    EXPECT_GT(y, last) << "at s = " << k / 100.0;
    last = y;
  }
  // Out of range and NaN are clamped, never passed on.
  EXPECT_EQ(toRgba8(timeColor(7.0)), toRgba8(timeColor(1.0)));
  EXPECT_EQ(toRgba8(timeColor(std::nan(""))), toRgba8(timeColor(0.0)));
}

TEST(SupersampleTest, AveragesBlocksAndFlipsRows) {
  // A 4 x 2 buffer, bottom row first, k = 2 -> a 2 x 1 image.
  // Left block: red values 0, 10 (bottom), 20, 30 (top): mean 15.
  // Right block: 100, 101, 102, 103: (406 + 2) / 4 = 102.
  unsigned char src[4 * 2 * 4] = {};
  const int red[2][4] = {{0, 10, 100, 101}, {20, 30, 102, 103}};
  for (int row = 0; row < 2; ++row) {
    for (int x = 0; x < 4; ++x) {
      src[(row * 4 + x) * 4] = static_cast<unsigned char>(red[row][x]);
      src[(row * 4 + x) * 4 + 3] = 255;
    }
  }
  Image out(2, 1);
  boxDownsampleFlip(src, 4, 2, 2, out);
  EXPECT_EQ(out.at(0, 0).r, 15);
  EXPECT_EQ(out.at(1, 0).r, 102);
  EXPECT_EQ(out.at(1, 0).a, 255);
}

TEST(SupersampleTest, TopOutputRowComesFromTheLastBufferRows) {
  // 3 x 6 buffer, k = 3 -> 1 x 2 image. Buffer rows 3..5 (the top in GL)
  // hold green 90, rows 0..2 hold 0: the image's row 0 (top) is 90.
  std::vector<unsigned char> src(3 * 6 * 4, 0);
  for (int row = 3; row < 6; ++row) {
    for (int x = 0; x < 3; ++x) src[(row * 3 + x) * 4 + 1] = 90;
  }
  Image out(1, 2);
  boxDownsampleFlip(src.data(), 3, 6, 3, out);
  EXPECT_EQ(out.at(0, 0).g, 90);
  EXPECT_EQ(out.at(0, 1).g, 0);
}

}  // namespace
}  // namespace lookout::render
