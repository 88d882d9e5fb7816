#pragma once
// What every figure shares: "nice" tick values (1, 2 or 5 times a power of
// ten), their labels, a plot frame that maps data to figure units, its grid,
// box, ticks and labels drawn on a Canvas, and a legend laid out in rows.

#include <string>
#include <vector>

#include "lookout/render/canvas.hpp"

namespace lookout::render {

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
  Box box() const { return {min_px, max_px}; }
};

struct AxisLabels {
  std::string x;
  std::string y;
};

// Light grid lines at the ticks (under the data).
void drawGrid(Canvas& canvas, const PlotFrame& frame, const Ticks& xt, const Ticks& yt, const Color& color);
// The box, the tick marks, their labels and the axis labels (over the data).
void drawAxes(Canvas& canvas, const PlotFrame& frame, const Ticks& xt, const Ticks& yt, const AxisLabels& labels,
              double font_px, const Color& color);
// Width the y tick labels take left of the frame, for the left margin.
double yTickWidth(Canvas& canvas, const Ticks& yt, double font_px);

// A legend: a swatch and a label per entry, laid out in rows no wider than
// max_width (right-aligned to `right`), starting at `top`.
struct LegendEntry {
  std::string label;
  Box swatch;  // where the entry's sample goes (filled in by layoutLegend)
  Box text;    // where its label goes
};

// Returns the bottom of the last row. font_px sets the swatch and row size.
double layoutLegend(Canvas& canvas, std::vector<LegendEntry>& entries, double right, double top, double max_width,
                    double font_px);
// The labels (the caller draws each swatch, which differ by figure).
void drawLegendLabels(Canvas& canvas, const std::vector<LegendEntry>& entries, double font_px, const Color& color);

}  // namespace lookout::render
