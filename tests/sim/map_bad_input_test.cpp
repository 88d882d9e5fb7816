// Bad map input that once slipped through (issue 13): an image header of
// 2^32 x 2^32, libpng printing its own message, a resolution of 1e-300, a
// map file nested too deeply.

#include <gtest/gtest.h>

#include <string>

#include "fixtures/temp_dir.hpp"
#include "lookout/sim/gray_image.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/ros_map.hpp"

namespace lookout::sim {
namespace {

using ::lookout::testing::TempDir;

InputError imageError(const std::string& path) {
  try {
    readGrayImage(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << path;
  return InputError("", 0, "", "");
}

InputError mapError(const std::string& path) {
  try {
    loadRosMap(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << path;
  return InputError("", 0, "", "");
}

TEST(MapBadInput, AHeaderOf2To32SquaredIsTooLargeNotEmpty) {
  // 4294967296 * 4294967296 = 2^64 wrapped to 0 in a long long: the image
  // once loaded as 0 x 0.
  TempDir dir;
  const InputError e = imageError(dir.write("huge.pgm", "P5\n4294967296 4294967296\n255\n"));
  EXPECT_EQ(e.rule().rfind("image is too large (4294967296 x 4294967296 pixels", 0), 0u) << e.rule();
  // One side alone too long: 2^27 x 1 > 2^26 cells.
  EXPECT_NE(imageError(dir.write("long.pgm", "P5\n134217728 1\n255\n")).rule().find("too large"), std::string::npos);
}

TEST(MapBadInput, LibpngPrintsNothingAndItsReasonIsInTheError) {
  // The 8-byte signature, then an IHDR chunk whose CRC is wrong.
  TempDir dir;
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + std::string("\0\0\0\x0dIHDR", 8) +
                          std::string("\0\0\0\x04\0\0\0\x04\x08\0\0\0\0", 13) + std::string("\0\0\0\0", 4);
  const std::string path = dir.write("bad.png", png);
  ::testing::internal::CaptureStderr();
  const InputError e = imageError(path);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(e.rule().rfind("not a readable PNG image (libpng: ", 0), 0u) << e.rule();
}

TEST(MapBadInput, AResolutionOf1eMinus300NamesItsRule) {
  // Once read as cells of 1e-300 m: a map smaller than an atom, "start lies
  // outside the map".
  TempDir dir;
  dir.write("map.pgm", "P2 2 2 255\n0 0 0 0\n");
  const InputError e = mapError(dir.write("map.yaml", "image: map.pgm\nresolution: 1e-300\norigin: [0, 0, 0]\n"));
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "resolution");
  EXPECT_EQ(e.rule(), "must be between 0.0001 and 10 (metres per cell), got 1e-300");
  const InputError far = mapError(dir.write("far.yaml", "image: map.pgm\nresolution: 1\norigin: [1e300, 0, 0]\n"));
  EXPECT_EQ(far.line(), 3);
  EXPECT_EQ(far.key(), "origin");
}

TEST(MapBadInput, TooDeepANestingSaysSoNotBadFile) {
  TempDir dir;
  const InputError e = mapError(dir.write("deep.yaml", "image: " + std::string(2100, '[') + std::string(2100, ']') + "\n"));
  EXPECT_NE(e.rule().find("nested more than 2000 levels deep"), std::string::npos) << e.rule();
}

TEST(MapBadInput, AKeyThatIsAListIsRefused) {
  TempDir dir;
  dir.write("map.pgm", "P2 2 2 255\n0 0 0 0\n");
  const InputError e = mapError(dir.write("map.yaml", "image: map.pgm\n? [a, b]: 1\nresolution: 1\norigin: [0, 0, 0]\n"));
  EXPECT_EQ(e.line(), 2);
}

}  // namespace
}  // namespace lookout::sim
