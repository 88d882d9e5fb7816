// FreeType text: measured, drawn where asked, and a clear error without a font.

#include <gtest/gtest.h>

#include "render/text.hpp"

namespace lookout::render {
namespace {

int darkPixels(const Image& image, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += image.at(x, y).r < 128 ? 1 : 0;
  }
  return n;
}

TEST(TextTest, MeasureGrowsWithTextAndSize) {
  Font font;
  const TextExtent one = font.measure("M", 20);
  const TextExtent two = font.measure("MM", 20);
  EXPECT_GT(one.width, 0);
  EXPECT_EQ(two.width, 2 * one.width);  // same advance twice, no kerning
  EXPECT_GT(font.measure("M", 40).width, one.width);
  // A capital has no descent; "g" does.
  EXPECT_EQ(one.descent, 0);
  EXPECT_GT(font.measure("g", 20).descent, 0);
  EXPECT_GT(one.ascent, 10);  // cap height of a 20 px font is about 14-15 px
}

TEST(TextTest, DrawsInkOnlyAroundItsBaseline) {
  Font font;
  Image image(200, 60, Color{1, 1, 1, 1});
  font.draw(image, 10, 40, "Lookout", 24, Color{0, 0, 0, 1});
  // Ink above the baseline (y 20..40) to the right of x = 10, none far below or left.
  EXPECT_GT(darkPixels(image, 10, 18, 120, 41), 50);
  EXPECT_EQ(darkPixels(image, 0, 50, 200, 60), 0);
  EXPECT_EQ(darkPixels(image, 0, 0, 8, 60), 0);
}

TEST(TextTest, RightAlignedTextEndsAtX) {
  Font font;
  Image image(200, 40, Color{1, 1, 1, 1});
  font.draw(image, 150, 30, "ends here", 16, Color{0, 0, 0, 1}, TextAlign::Right);
  EXPECT_EQ(darkPixels(image, 152, 0, 200, 40), 0);
  EXPECT_GT(darkPixels(image, 60, 0, 150, 40), 20);
}

TEST(TextTest, VerticalTextIsTallerThanWide) {
  Font font;
  Image image(60, 200, Color{1, 1, 1, 1});
  font.drawVertical(image, 30, 100, "speed [m/s]", 16, Color{0, 0, 0, 1});
  int min_x = 60, max_x = 0, min_y = 200, max_y = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 60; ++x) {
      if (image.at(x, y).r < 128) {
        min_x = std::min(min_x, x);
        max_x = std::max(max_x, x);
        min_y = std::min(min_y, y);
        max_y = std::max(max_y, y);
      }
    }
  }
  EXPECT_GT(max_y - min_y, 3 * (max_x - min_x));
  EXPECT_LE(max_x, 34);  // glyphs stand left of their baseline column (x = 30) when rotated
}

TEST(TextTest, MissingFontNamesTheFileAndThePackage) {
  try {
    Font font("/no/such/font.ttf");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/font.ttf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("fonts-dejavu-core"), std::string::npos);
  }
}

TEST(TextTest, DecodesUtf8) {
  // "aω" = 61, CF 89 -> U+0061, U+03C9; a lone continuation byte -> U+FFFD.
  EXPECT_EQ(decodeUtf8("a\xcf\x89"), (std::u32string{0x61, 0x3c9}));
  EXPECT_EQ(decodeUtf8("\x89z"), (std::u32string{0xfffd, 0x7a}));
  EXPECT_EQ(decodeUtf8("\xcf"), (std::u32string{0xfffd}));  // truncated sequence
}

}  // namespace
}  // namespace lookout::render
