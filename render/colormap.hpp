#pragma once
// The time colour scale of the planned poses, the path plots and their
// colour bars: viridis (van der Walt and Smith's map, matplotlib's default),
// dark purple at the start through blue and green to yellow at the end. Its
// lightness rises steadily, so it reads in grey print and to colour-blind
// readers, which a rainbow (jet) does not.

#include <cstddef>

#include "lookout/render/image.hpp"

namespace lookout::render {

// s in [0, 1] (clamped; NaN gives the start colour).
Color timeColor(double s);

// Relative luminance (Rec. 709 weights), for the grey-print check.
double luminance(const Color& c);

}  // namespace lookout::render

namespace lookout::render {

// Colours for categories (people, runs, planners): matplotlib's tab10, the
// first eight (blue, orange, green, red, purple, brown, pink, grey). Index i
// cycles.
Color categoryColor(std::size_t i);

}  // namespace lookout::render
