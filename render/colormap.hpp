#pragma once
// The time colour scale used for planned poses, the path plot and its colour
// bar: blue at the start, through cyan, green and yellow, to red at the end
// (the paper's Figs. 5, 7 and 9 run blue to red the same way).

#include "render/image.hpp"

namespace lookout::render {

// s in [0, 1] (clamped; NaN gives the start colour).
Color timeColor(double s);

}  // namespace lookout::render
