#pragma once
// What every plot shares: "nice" tick values (1, 2 or 5 times a power of
// ten), their labels, and a plot frame that maps data to pixels and draws
// the box, ticks, grid and labels (lines through GL, text on the CPU).

#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/primitives.hpp"

namespace lookout::render {

class Font;

struct Ticks {
  std::vector<double> values;  // within [lo, hi]
  double step = 1.0;
};

// About `target` ticks covering [lo, hi], at multiples of a step of
// 1, 2 or 5 times a power of ten. lo == hi gives the single tick lo.
Ticks niceTicks(double lo, double hi, int target = 6);

// A tick label with as many decimals as the step needs ("0.5", "10", "-2").
std::string tickLabel(double value, double step);

struct PlotFrame {
  Vec2 min_px = Vec2::Zero();  // top-left of the data area
  Vec2 max_px = Vec2::Zero();  // bottom-right
  double x_lo = 0.0, x_hi = 1.0;
  double y_lo = 0.0, y_hi = 1.0;

  Vec2 toPixel(double x, double y) const;
};

struct AxisLabels {
  std::string title;
  std::string x;
  std::string y;
};

// Light grid lines at the ticks (under the data).
void drawGrid(const Painter& painter, const PlotFrame& frame, const Ticks& xt, const Ticks& yt, const Color& color);
// The box and the tick marks (over the data).
void drawAxes(const Painter& painter, const PlotFrame& frame, const Ticks& xt, const Ticks& yt, const Color& color);
// Tick labels, axis labels and title, blended into the read-back image.
void drawAxisText(Image& image, Font& font, const PlotFrame& frame, const Ticks& xt, const Ticks& yt,
                  const AxisLabels& labels, int font_px, const Color& color);

}  // namespace lookout::render
