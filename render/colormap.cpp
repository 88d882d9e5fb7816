// Piecewise-linear blue -> cyan -> green -> yellow -> red (see colormap.hpp).

#include "render/colormap.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::render {

Color timeColor(double s) {
  static const Color stops[] = {
      {0.10f, 0.20f, 0.90f, 1.0f},  // blue
      {0.05f, 0.75f, 0.90f, 1.0f},  // cyan
      {0.15f, 0.75f, 0.20f, 1.0f},  // green
      {0.95f, 0.80f, 0.10f, 1.0f},  // yellow
      {0.90f, 0.10f, 0.10f, 1.0f},  // red
  };
  if (!std::isfinite(s)) s = 0.0;
  const double x = std::clamp(s, 0.0, 1.0) * 4.0;
  const int i = std::min(static_cast<int>(x), 3);
  return mix(stops[i], stops[i + 1], x - i);
}

}  // namespace lookout::render
