// Ticks, frame, axes and legend of a figure (see plot_axes.hpp).

#include "lookout/render/plot_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lookout::render {

Ticks niceTicks(double lo, double hi, int target) {
  Ticks ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 0.0) {
    ticks.values = {lo};
    return ticks;
  }
  const double raw = (hi - lo) / std::max(1, target);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / power;
  const double nice = fraction <= 1.0 ? 1.0 : fraction <= 2.0 ? 2.0 : fraction <= 5.0 ? 5.0 : 10.0;
  ticks.step = nice * power;
  const double eps = 1e-9 * ticks.step;
  for (double k = std::ceil((lo - eps) / ticks.step); k * ticks.step <= hi + eps; k += 1.0) {
    const double v = k * ticks.step;
    ticks.values.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return ticks;
}

std::string tickLabel(double value, double step) {
  int decimals = 0;
  if (step > 0.0 && step < 1.0) decimals = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  if (std::abs(value) < 1e-9 * std::max(step, 1e-300)) value = 0.0;  // no "-0"
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

Vec2 PlotFrame::toPixel(double x, double y) const {
  const double sx = (x - x_lo) / (x_hi - x_lo);
  const double sy = (y - y_lo) / (y_hi - y_lo);
  return {min_px.x() + sx * (max_px.x() - min_px.x()), max_px.y() - sy * (max_px.y() - min_px.y())};
}

void drawGrid(Canvas& canvas, const PlotFrame& f, const Ticks& xt, const Ticks& yt, const Color& color) {
  for (double x : xt.values) canvas.line(f.toPixel(x, f.y_lo), f.toPixel(x, f.y_hi), 1.0, color);
  for (double y : yt.values) canvas.line(f.toPixel(f.x_lo, y), f.toPixel(f.x_hi, y), 1.0, color);
}

double yTickWidth(Canvas& canvas, const Ticks& yt, double font_px) {
  double widest = 0.0;
  for (double y : yt.values) widest = std::max(widest, canvas.measure(tickLabel(y, yt.step), font_px).width);
  return widest;
}

void drawAxes(Canvas& canvas, const PlotFrame& f, const Ticks& xt, const Ticks& yt, const AxisLabels& labels,
              double font_px, const Color& color) {
  canvas.rectOutline(f.min_px, f.max_px, 1.2, color);
  const double tick = 6.0, gap = 0.4 * font_px;
  for (double x : xt.values) {
    const Vec2 p = f.toPixel(x, f.y_lo);
    canvas.line(p, p + Vec2(0.0, tick), 1.2, color);
    canvas.text(p.x(), p.y() + tick + gap + font_px, tickLabel(x, xt.step), font_px, color, TextAlign::Center);
  }
  for (double y : yt.values) {
    const Vec2 p = f.toPixel(f.x_lo, y);
    canvas.line(p, p - Vec2(tick, 0.0), 1.2, color);
    canvas.text(p.x() - tick - gap, p.y() + 0.35 * font_px, tickLabel(y, yt.step), font_px, color, TextAlign::Right);
  }
  const double mid_x = 0.5 * (f.min_px.x() + f.max_px.x()), mid_y = 0.5 * (f.min_px.y() + f.max_px.y());
  if (!labels.x.empty()) {
    canvas.text(mid_x, f.max_px.y() + tick + 2.0 * gap + 2.1 * font_px, labels.x, font_px, color, TextAlign::Center);
  }
  if (!labels.y.empty()) {
    canvas.textUp(f.min_px.x() - tick - 2.0 * gap - yTickWidth(canvas, yt, font_px) - 0.3 * font_px, mid_y, labels.y,
                  font_px, color);
  }
}

double layoutLegend(Canvas& canvas, std::vector<LegendEntry>& entries, double right, double top, double max_width,
                    double font_px) {
  const double swatch_w = 1.8 * font_px, swatch_h = 0.9 * font_px, gap = 0.4 * font_px, item_gap = 1.2 * font_px;
  const double row_h = 1.5 * font_px;
  // Rows of entries, each as wide as fits.
  std::vector<std::vector<std::size_t>> rows(1);
  std::vector<double> widths(1, 0.0);
  std::vector<double> item(entries.size());
  for (std::size_t i = 0; i < entries.size(); ++i) {
    item[i] = swatch_w + gap + canvas.measure(entries[i].label, font_px).width;
    const double grown = widths.back() + (rows.back().empty() ? 0.0 : item_gap) + item[i];
    if (!rows.back().empty() && grown > max_width) {
      rows.emplace_back();
      widths.push_back(0.0);
    }
    widths.back() += (rows.back().empty() ? 0.0 : item_gap) + item[i];
    rows.back().push_back(i);
  }
  double bottom = top;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = right - widths[r];
    const double y = top + r * row_h;
    for (std::size_t i : rows[r]) {
      entries[i].swatch = {{x, y}, {x + swatch_w, y + swatch_h}};
      const double baseline = y + 0.5 * swatch_h + 0.36 * font_px;
      entries[i].text = canvas.textBox(x + swatch_w + gap, baseline, entries[i].label, font_px);
      x += item[i] + item_gap;
      bottom = std::max(bottom, std::max(entries[i].swatch.max.y(), entries[i].text.max.y()));
    }
  }
  return entries.empty() ? top : bottom;
}

void drawLegendLabels(Canvas& canvas, const std::vector<LegendEntry>& entries, double font_px, const Color& color) {
  for (const auto& e : entries) {
    const double baseline = 0.5 * (e.swatch.min.y() + e.swatch.max.y()) + 0.36 * font_px;
    canvas.text(e.text.min.x(), baseline, e.label, font_px, color);
  }
}

}  // namespace lookout::render
