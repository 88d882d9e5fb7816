// PNG files: what is written reads back byte for byte.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "lookout/render/png_io.hpp"
#include "render_fixture.hpp"

namespace lookout::render {
namespace {

TEST(PngIoTest, WrittenImageReadsBackEqual) {
  // 7 x 5 (odd sizes, so no row padding hides a stride bug), every byte
  // different along a row, alpha varying too.
  Image image(7, 5);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* p = image.pixel(x, y);
      p[0] = static_cast<std::uint8_t>(x * 30);
      p[1] = static_cast<std::uint8_t>(y * 50);
      p[2] = static_cast<std::uint8_t>(x * y * 7);
      p[3] = static_cast<std::uint8_t>(255 - x * y);
    }
  }
  const std::string path = testing::freshDir("png") + "/image.png";
  writePng(path, image);
  const Image back = readPng(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 5);
  EXPECT_EQ(back.rgba, image.rgba);
  // Row 0 is the top: pixel (6, 0) was (180, 0, 0, 255).
  EXPECT_EQ(back.at(6, 0), (Rgba8{180, 0, 0, 255}));
}

TEST(PngIoTest, EveryCompressionLevelRoundTrips) {
  Image image(16, 16, Color{0.2f, 0.4f, 0.6f, 1.0f});
  const std::string dir = testing::freshDir("png_levels");
  for (int level : {0, 1, 9}) {
    const std::string path = dir + "/l" + std::to_string(level) + ".png";
    writePng(path, image, level);
    EXPECT_EQ(readPng(path).rgba, image.rgba) << "level " << level;
  }
}

TEST(PngIoTest, MissingOrBrokenFilesThrow) {
  const std::string dir = testing::freshDir("png_bad");
  EXPECT_THROW(readPng(dir + "/none.png"), std::runtime_error);
  std::ofstream(dir + "/text.png") << "not a png at all";
  EXPECT_THROW(readPng(dir + "/text.png"), std::runtime_error);
  EXPECT_THROW(writePng(dir + "/no/such/folder/x.png", Image(2, 2)), std::runtime_error);
}

}  // namespace
}  // namespace lookout::render
