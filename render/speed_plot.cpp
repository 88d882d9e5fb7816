// speed.png: linear and angular speed over time, mode changes marked (see
// plots.hpp).

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/gl_context.hpp"
#include "render/plot_axes.hpp"
#include "render/plots.hpp"

namespace lookout::render {

namespace {

struct ModeChange {
  double time = 0.0;
  std::string mode;
};

std::vector<ModeChange> modeChanges(const std::vector<scenarios::StepRecord>& steps) {
  std::vector<ModeChange> changes;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    if (steps[i].mode != steps[i - 1].mode) changes.push_back({steps[i].time, planner::plannerModeName(steps[i].mode)});
  }
  return changes;
}

// Dashes along a vertical line, for the mode changes.
void dashedVertical(LineBatch& batch, const Vec2& top, const Vec2& bottom, const Color& c) {
  for (double y = top.y(); y < bottom.y(); y += 9.0) batch.add({top.x(), y}, {top.x(), std::min(y + 5.0, bottom.y())}, c);
}

}  // namespace

Image speedPlot(const std::vector<scenarios::StepRecord>& steps, const scenarios::EpisodeInfo& info,
                const PlotStyle& style) {
  if (steps.empty()) throw std::invalid_argument("speedPlot: no recorded steps");
  const int width = style.speed_width_px, height = style.speed_height_px;
  const double fp = style.font_px;

  PlotFrame frame;
  frame.min_px = {80.0, 50.0 + 1.6 * fp};  // room for the mode labels above the data
  frame.max_px = {width - 30.0, height - 70.0};
  frame.x_lo = steps.front().time;
  frame.x_hi = std::max(steps.back().time, frame.x_lo + 1e-3);
  double lo = 0.0, hi = 0.0;
  for (const auto& s : steps) {
    lo = std::min({lo, s.twist.v, s.twist.w});
    hi = std::max({hi, s.twist.v, s.twist.w});
  }
  const double pad = std::max(0.05, 0.08 * (hi - lo));
  frame.y_lo = lo - pad;  // below zero too, so that a zero speed stays off the axis
  frame.y_hi = hi + pad;
  const Ticks xt = niceTicks(frame.x_lo, frame.x_hi, 8);
  const Ticks yt = niceTicks(frame.y_lo, frame.y_hi, 6);

  GlContext gl(GlContextConfig{width, height, style.samples, Antialiasing::Auto});
  gl.beginFrame(Color{1, 1, 1, 1});
  const Painter painter(gl);
  drawGrid(painter, frame, xt, yt, style.grid);
  if (frame.y_lo < 0.0) painter.line(frame.toPixel(frame.x_lo, 0.0), frame.toPixel(frame.x_hi, 0.0), 1.0, style.mode_line);

  const auto changes = modeChanges(steps);
  LineBatch dashes;
  for (const auto& c : changes) {
    dashedVertical(dashes, frame.toPixel(c.time, frame.y_hi), frame.toPixel(c.time, frame.y_lo), style.mode_line);
  }
  painter.lines(dashes, 1.2);

  std::vector<Vec2> linear, angular;
  for (const auto& s : steps) {
    linear.push_back(frame.toPixel(s.time, s.twist.v));
    angular.push_back(frame.toPixel(s.time, s.twist.w));
  }
  painter.polyline(angular, 2.0, style.angular);
  painter.polyline(linear, 2.0, style.linear);

  // Legend in the top row, right-aligned above the data (it hides no data).
  Font font(style.font_path);
  const std::string linear_label = "linear v [m/s]", angular_label = "angular \u03c9 [rad/s]";
  const double top_row = 0.6 * frame.min_px.y() - 0.8 * fp;  // baseline of the title and legend
  const double sample = 2.0 * fp, gap = 6.0;
  const double angular_text = frame.max_px.x() - font.measure(angular_label, style.font_px).width;
  const double angular_line = angular_text - gap - sample;
  const double linear_text = angular_line - 1.5 * fp - font.measure(linear_label, style.font_px).width;
  const double linear_line = linear_text - gap - sample;
  const double line_y = top_row - 0.35 * fp;
  painter.line({linear_line, line_y}, {linear_line + sample, line_y}, 2.0, style.linear);
  painter.line({angular_line, line_y}, {angular_line + sample, line_y}, 2.0, style.angular);
  drawAxes(painter, frame, xt, yt, style.axes);

  Image image;
  gl.readBack(image);
  const std::string title = "speed: " + (info.scenario_name.empty() ? std::string("run") : info.scenario_name) +
                            (info.planner.empty() ? "" : " (" + info.planner + ")");
  drawAxisText(image, font, frame, xt, yt, AxisLabels{"", "time [s]", "speed [m/s, rad/s]"}, style.font_px,
               style.axes);
  font.draw(image, frame.min_px.x(), top_row, title, static_cast<int>(std::lround(1.2 * fp)), style.axes);
  font.draw(image, linear_text, top_row, linear_label, style.font_px, style.axes);
  font.draw(image, angular_text, top_row, angular_label, style.font_px, style.axes);

  // Mode labels above the data area: the first mode at the left, then each change.
  const int label_px = std::max(9, style.font_px - 2);
  font.draw(image, frame.min_px.x() + 3.0, frame.min_px.y() - 0.5 * fp, planner::plannerModeName(steps.front().mode), label_px,
            style.mode_line);
  double last_right = frame.min_px.x() + 3.0 + font.measure(planner::plannerModeName(steps.front().mode), label_px).width;
  int row = 0;
  for (const auto& c : changes) {
    const Vec2 top = frame.toPixel(c.time, frame.y_hi);
    const int w = font.measure(c.mode, label_px).width;
    // Staggered one row up when it would overlap the previous label.
    row = top.x() - 0.5 * w < last_right + 4.0 ? 1 - row : 0;
    font.draw(image, top.x(), frame.min_px.y() - 0.5 * fp - row * 1.2 * label_px, c.mode, label_px, style.mode_line,
              TextAlign::Center);
    last_right = top.x() + 0.5 * w;
  }
  return image;
}

}  // namespace lookout::render
