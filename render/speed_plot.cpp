// speed.*: linear and angular speed over time under a strip of the planner's
// modes (see plots.hpp). The modes are named in the legend, never at their
// change points, so quick changes cannot crowd their labels and a long name
// such as "approaching_goal" is never cut at the edge.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "lookout/render/plots.hpp"

namespace lookout::render {

namespace {

constexpr double kLeft = 72, kRight = 24, kBottom = 62;

// Modes told apart by lightness as well as hue (grey print).
Color modeColor(planner::PlannerMode mode) {
  switch (mode) {
    case planner::PlannerMode::Normal: return {0.82f, 0.84f, 0.88f, 1.0f};
    case planner::PlannerMode::PassThrough: return {0.93f, 0.55f, 0.20f, 1.0f};
    case planner::PlannerMode::ApproachingGoal: return {0.20f, 0.45f, 0.30f, 1.0f};
  }
  return {0.5f, 0.5f, 0.5f, 1.0f};
}

const planner::PlannerMode kModes[] = {planner::PlannerMode::Normal, planner::PlannerMode::PassThrough,
                                       planner::PlannerMode::ApproachingGoal};

std::vector<planner::PlannerMode> modesUsed(const std::vector<scenarios::StepRecord>& steps) {
  std::vector<planner::PlannerMode> used;
  for (planner::PlannerMode m : kModes) {
    if (std::any_of(steps.begin(), steps.end(), [m](const auto& s) { return s.mode == m; })) used.push_back(m);
  }
  return used;
}

}  // namespace

SpeedLayout speedLayout(Canvas& canvas, const std::vector<scenarios::StepRecord>& steps,
                        const scenarios::EpisodeInfo& info, const PlotStyle& style) {
  (void)info;
  if (steps.empty()) throw std::invalid_argument("speed figure: no recorded steps");
  SpeedLayout layout;
  const double fp = style.font_px;
  layout.width = style.speed_width_px;
  layout.height = style.speed_height_px;
  layout.legend = {{"linear v [m/s]", {}, {}}, {"angular \u03c9 [rad/s]", {}, {}}};
  for (planner::PlannerMode m : modesUsed(steps)) {
    layout.legend.push_back({std::string("mode ") + planner::plannerModeName(m), {}, {}});
  }
  const double legend_top = 12.0 + 1.8 * fp;
  const double legend_bottom =
      layoutLegend(canvas, layout.legend, layout.width - kRight, legend_top, layout.width - kLeft - kRight, fp);

  PlotFrame& f = layout.frame;
  f.x_lo = steps.front().time;
  f.x_hi = std::max(steps.back().time, f.x_lo + 1e-3);
  double lo = 0.0, hi = 0.0;
  for (const auto& s : steps) {
    lo = std::min({lo, s.twist.v, s.twist.w});
    hi = std::max({hi, s.twist.v, s.twist.w});
  }
  const double pad = std::max(0.05, 0.08 * (hi - lo));
  f.y_lo = lo - pad;  // below zero too, so that a zero speed stays off the axis
  f.y_hi = hi + pad;
  layout.x_ticks = niceTicks(f.x_lo, f.x_hi, 8);
  layout.y_ticks = niceTicks(f.y_lo, f.y_hi, 6);
  const double left = std::max(kLeft, 30.0 + 1.6 * fp + yTickWidth(canvas, layout.y_ticks, fp));
  const double strip_top = legend_bottom + 0.7 * fp, strip_h = 0.9 * fp;
  layout.mode_strip = {{left, strip_top}, {layout.width - kRight, strip_top + strip_h}};
  f.min_px = {left, strip_top + strip_h + 4.0};
  f.max_px = {layout.width - kRight, layout.height - kBottom};
  return layout;
}

void drawSpeedPlot(Canvas& canvas, const SpeedLayout& layout, const std::vector<scenarios::StepRecord>& steps,
                   const scenarios::EpisodeInfo& info, const PlotStyle& style) {
  const double fp = style.font_px;
  const PlotFrame& f = layout.frame;
  canvas.fill(Color{1, 1, 1, 1});
  drawGrid(canvas, f, layout.x_ticks, layout.y_ticks, style.grid);
  if (f.y_lo < 0.0) canvas.line(f.toPixel(f.x_lo, 0.0), f.toPixel(f.x_hi, 0.0), 1.0, Color{0.45f, 0.45f, 0.45f, 1.0f});

  // The mode strip: each step's mode from its time to the next step's, and a
  // light line down the plot at each change.
  const Box& strip = layout.mode_strip;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double t0 = steps[i].time, t1 = i + 1 < steps.size() ? steps[i + 1].time : f.x_hi;
    const double x0 = f.toPixel(t0, 0).x(), x1 = std::max(f.toPixel(t1, 0).x(), x0 + 0.5);
    canvas.rect({x0, strip.min.y()}, {x1 + 0.3, strip.max.y()}, modeColor(steps[i].mode));
    if (i > 0 && steps[i].mode != steps[i - 1].mode) {
      canvas.line(f.toPixel(t0, f.y_hi), f.toPixel(t0, f.y_lo), 1.0, Color{0.55f, 0.55f, 0.58f, 1.0f}, 4.0);
    }
  }
  canvas.rectOutline(strip.min, strip.max, 1.0, style.axes);

  canvas.clip(f.box());
  std::vector<Vec2> linear, angular;
  for (const auto& s : steps) {
    linear.push_back(f.toPixel(s.time, s.twist.v));
    angular.push_back(f.toPixel(s.time, s.twist.w));
  }
  canvas.polyline(angular, 2.0, style.angular);
  canvas.polyline(linear, 2.0, style.linear);
  canvas.unclip();
  drawAxes(canvas, f, layout.x_ticks, layout.y_ticks, AxisLabels{"time [s]", "speed [m/s, rad/s]"}, fp, style.axes);

  const std::vector<planner::PlannerMode> used = modesUsed(steps);
  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    const Box& b = layout.legend[i].swatch;
    const Vec2 left(b.min.x(), 0.5 * (b.min.y() + b.max.y())), right(b.max.x(), left.y());
    if (i == 0) canvas.line(left, right, 2.0, style.linear);
    else if (i == 1) canvas.line(left, right, 2.0, style.angular);
    else {
      canvas.rect(b.min, b.max, modeColor(used[i - 2]));
      canvas.rectOutline(b.min, b.max, 1.0, style.axes);
    }
  }
  drawLegendLabels(canvas, layout.legend, fp, style.axes);
  const std::string title = "speed: " + (info.scenario_name.empty() ? std::string("run") : info.scenario_name) +
                            (info.planner.empty() ? "" : " (" + info.planner + ")");
  canvas.text(f.min_px.x(), 12.0 + 1.2 * fp, title, 1.2 * fp, style.axes);
}

}  // namespace lookout::render
