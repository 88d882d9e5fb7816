#pragma once
// PNG files through libpng: frames, plots, and reading them back in tests.

#include <string>

#include "lookout/render/image.hpp"

namespace lookout::render {

// Writes an 8-bit RGBA PNG; throws std::runtime_error when the file cannot be
// written. compression: zlib level 0..9 (1 is fast and still small for flat
// synthetic images).
void writePng(const std::string& path, const Image& image, int compression = 1);

// Reads any PNG libpng can read, converted to 8-bit RGBA; throws
// std::runtime_error when the file is missing or not a PNG.
Image readPng(const std::string& path);

}  // namespace lookout::render
