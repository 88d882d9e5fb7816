// Viridis, piecewise linear through nine of its samples (see colormap.hpp).

#include "lookout/render/colormap.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::render {

Color timeColor(double s) {
  // matplotlib's viridis at 0, 1/8, ..., 1.
  static const Color stops[] = {
      {0.267004f, 0.004874f, 0.329415f, 1.0f}, {0.282623f, 0.140926f, 0.457517f, 1.0f},
      {0.229739f, 0.322361f, 0.545706f, 1.0f}, {0.172719f, 0.448791f, 0.557885f, 1.0f},
      {0.127568f, 0.566949f, 0.550556f, 1.0f}, {0.157851f, 0.683765f, 0.501686f, 1.0f},
      {0.369214f, 0.788888f, 0.382914f, 1.0f}, {0.678489f, 0.863742f, 0.189503f, 1.0f},
      {0.993248f, 0.906157f, 0.143936f, 1.0f},
  };
  if (!std::isfinite(s)) s = 0.0;
  const double x = std::clamp(s, 0.0, 1.0) * 8.0;
  const int i = std::min(static_cast<int>(x), 7);
  return mix(stops[i], stops[i + 1], x - i);
}

double luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

}  // namespace lookout::render

namespace lookout::render {

Color categoryColor(std::size_t i) {
  static const Color tab10[] = {{0.122f, 0.467f, 0.706f, 1.0f}, {1.000f, 0.498f, 0.055f, 1.0f},
                                {0.173f, 0.627f, 0.173f, 1.0f}, {0.839f, 0.153f, 0.157f, 1.0f},
                                {0.580f, 0.404f, 0.741f, 1.0f}, {0.549f, 0.337f, 0.294f, 1.0f},
                                {0.890f, 0.467f, 0.761f, 1.0f}, {0.498f, 0.498f, 0.498f, 1.0f}};
  return tab10[i % 8];
}

}  // namespace lookout::render
