#pragma once
// The read-back half of supersampling: average each k x k block of a buffer
// drawn at k times the size into one pixel (a box filter), flipping GL's
// bottom-up rows into the image's top-down order on the way.

#include "lookout/render/image.hpp"

namespace lookout::render {

// src: (width x height) RGBA bytes, bottom row first; width and height are
// multiples of k. Writes image rows out_y0 .. out_y0 + height / k - 1 of out
// (already width / k wide): a whole buffer with out_y0 = 0, or one band of it.
void boxDownsampleFlip(const unsigned char* src, int width, int height, int k, Image& out, int out_y0 = 0);

}  // namespace lookout::render
