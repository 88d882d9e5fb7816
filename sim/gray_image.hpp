#pragma once
// Reading a map image as 8-bit gray, the way map_server sees it: PGM (P5 and
// P2, any maxval) and PNG (any bit depth, gray or colour, with or without
// alpha; colour channels averaged, alpha ignored). Row 0 is the top row.

#include <cstdint>
#include <string>
#include <vector>

namespace lookout::sim {

struct GrayImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first

  std::uint8_t at(int x, int row) const { return pixels[static_cast<std::size_t>(row) * width + x]; }
};

// Throws InputError (file = path, line 0) when the file is missing or is not a
// readable PGM or PNG.
GrayImage readGrayImage(const std::string& path);

// Writes an 8-bit gray PNG (used by tests and tools that make maps).
void writeGrayPng(const std::string& path, const GrayImage& image);

}  // namespace lookout::sim
