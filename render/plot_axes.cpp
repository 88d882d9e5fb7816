// Ticks, frame and axes of a plot (see plot_axes.hpp).

#include "render/plot_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/text.hpp"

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

void drawGrid(const Painter& painter, const PlotFrame& f, const Ticks& xt, const Ticks& yt, const Color& color) {
  LineBatch batch;
  for (double x : xt.values) batch.add(f.toPixel(x, f.y_lo), f.toPixel(x, f.y_hi), color);
  for (double y : yt.values) batch.add(f.toPixel(f.x_lo, y), f.toPixel(f.x_hi, y), color);
  painter.lines(batch, 1.0);
}

void drawAxes(const Painter& painter, const PlotFrame& f, const Ticks& xt, const Ticks& yt, const Color& color) {
  const std::vector<Vec2> box = {f.min_px, {f.max_px.x(), f.min_px.y()}, f.max_px, {f.min_px.x(), f.max_px.y()}};
  painter.polyline(box, 1.2, color, true);
  const double tick = 6.0;
  LineBatch batch;
  for (double x : xt.values) {
    const Vec2 p = f.toPixel(x, f.y_lo);
    batch.add(p, p + Vec2(0.0, tick), color);
  }
  for (double y : yt.values) {
    const Vec2 p = f.toPixel(f.x_lo, y);
    batch.add(p, p - Vec2(tick, 0.0), color);
  }
  painter.lines(batch, 1.2);
}

void drawAxisText(Image& image, Font& font, const PlotFrame& f, const Ticks& xt, const Ticks& yt,
                  const AxisLabels& labels, int font_px, const Color& color) {
  const double gap = 0.6 * font_px;
  int widest = 0;
  for (double x : xt.values) {
    const Vec2 p = f.toPixel(x, f.y_lo);
    font.draw(image, p.x(), p.y() + 6.0 + gap + font_px, tickLabel(x, xt.step), font_px, color, TextAlign::Center);
  }
  for (double y : yt.values) {
    const Vec2 p = f.toPixel(f.x_lo, y);
    const std::string text = tickLabel(y, yt.step);
    widest = std::max(widest, font.measure(text, font_px).width);
    font.draw(image, p.x() - 6.0 - gap, p.y() + 0.35 * font_px, text, font_px, color, TextAlign::Right);
  }
  const double mid_x = 0.5 * (f.min_px.x() + f.max_px.x());
  const double mid_y = 0.5 * (f.min_px.y() + f.max_px.y());
  if (!labels.x.empty()) {
    font.draw(image, mid_x, f.max_px.y() + 6.0 + 2.0 * gap + 2.2 * font_px, labels.x, font_px, color,
              TextAlign::Center);
  }
  if (!labels.y.empty()) {
    font.drawVertical(image, f.min_px.x() - 6.0 - 2.0 * gap - widest - 0.3 * font_px, mid_y, labels.y, font_px,
                      color);
  }
  if (!labels.title.empty()) {
    const int title_px = static_cast<int>(std::lround(font_px * 1.2));
    font.draw(image, mid_x, f.min_px.y() - gap, labels.title, title_px, color, TextAlign::Center);
  }
}

}  // namespace lookout::render
