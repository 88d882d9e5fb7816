// distance.*: centre distance and clearance to each person over time, over
// the proxemic zones, the closest approach marked (see plots.hpp).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lookout/render/colormap.hpp"
#include "lookout/render/label_placer.hpp"
#include "lookout/render/plots.hpp"

namespace lookout::render {

namespace {

constexpr double kLeft = 72, kRight = 24, kBottom = 62;

std::string title(const scenarios::EpisodeInfo& info) {
  return "distance to people: " + (info.scenario_name.empty() ? std::string("run") : info.scenario_name) +
         (info.planner.empty() ? "" : " (" + info.planner + ")");
}

std::string closestNote(const ClosestApproach& c) {
  char text[128];
  std::snprintf(text, sizeof text, "closest %.2f m (clearance %.2f m), t = %.1f s", c.distance, c.clearance, c.time);
  return text;
}

double centreDistance(const scenarios::StepRecord& s, std::size_t h) {
  return (s.humans[h].position - s.robot.position()).norm();
}

}  // namespace

DistanceLayout distanceLayout(Canvas& canvas, const std::vector<scenarios::StepRecord>& steps,
                              const scenarios::EpisodeInfo& info, const PlotStyle& style) {
  if (steps.empty()) throw std::invalid_argument("distance figure: no recorded steps");
  DistanceLayout layout;
  const double fp = style.font_px;
  layout.width = style.distance_width_px;
  layout.height = style.distance_height_px;
  const std::size_t people = steps.front().humans.size();

  // The legend: each person's colour, then the two line styles and the marker.
  for (std::size_t h = 0; h < people; ++h) layout.legend.push_back({personName(info, h), {}, {}});
  if (people > 0) {
    for (const char* label : {"centre distance", "clearance (surface)", "closest approach"}) {
      layout.legend.push_back({label, {}, {}});
    }
  }
  const double legend_top = 12.0 + 1.2 * fp + 0.6 * fp;
  const double legend_bottom = layoutLegend(canvas, layout.legend, layout.width - kRight, legend_top,
                                            layout.width - kLeft - kRight, fp);

  // Data range: from below the smallest clearance (0 at least) to past the
  // social zone, capped at three times it so a far person does not flatten
  // the near part.
  double lo = 0.0, hi = kSocialZone;
  for (const auto& s : steps) {
    for (std::size_t h = 0; h < s.humans.size(); ++h) {
      const double d = centreDistance(s, h);
      lo = std::min(lo, d - info.robot_radius - s.humans[h].radius);
      hi = std::max(hi, d);
    }
  }
  PlotFrame& f = layout.frame;
  f.x_lo = steps.front().time;
  f.x_hi = std::max(steps.back().time, f.x_lo + 1e-3);
  f.y_lo = lo < 0.0 ? lo - 0.05 * (std::min(hi, 3.0 * kSocialZone) - lo) : 0.0;
  f.y_hi = 1.04 * std::min(hi, 3.0 * kSocialZone);
  layout.x_ticks = niceTicks(f.x_lo, f.x_hi, 8);
  layout.y_ticks = niceTicks(f.y_lo, f.y_hi, 7);
  f.min_px = {std::max(kLeft, 30.0 + 1.6 * fp + yTickWidth(canvas, layout.y_ticks, fp)),
              (people > 0 ? legend_bottom : legend_top) + 0.9 * fp};
  f.max_px = {layout.width - kRight, layout.height - kBottom};

  layout.closest = closestApproach(steps, info.robot_radius);
  if (layout.closest.person >= 0) layout.closest_px = f.toPixel(layout.closest.time, layout.closest.distance);
  return layout;
}

void drawDistancePlot(Canvas& canvas, const DistanceLayout& layout, const std::vector<scenarios::StepRecord>& steps,
                      const scenarios::EpisodeInfo& info, const PlotStyle& style) {
  const double fp = style.font_px;
  const PlotFrame& f = layout.frame;
  const std::size_t people = steps.front().humans.size();
  canvas.fill(Color{1, 1, 1, 1});

  // The zones as bands across the plot, darker the closer, named at the right.
  canvas.clip(f.box());
  const struct {
    double from, to;
    const char* name;
    Color color;
  } zones[] = {{-1e9, kIntimateZone, "intimate < 0.45 m", style.intimate},
               {kIntimateZone, kPersonalZone, "personal 0.45-1.2 m", style.personal},
               {kPersonalZone, kSocialZone, "social 1.2-3.6 m", style.social}};
  for (const auto& z : zones) {
    const double from = std::max(z.from, f.y_lo), to = std::min(z.to, f.y_hi);
    if (to > from) canvas.rect(f.toPixel(f.x_lo, to), f.toPixel(f.x_hi, from), z.color);
  }
  drawGrid(canvas, f, layout.x_ticks, layout.y_ticks, style.grid.withAlpha(0.7f));
  if (f.y_lo < 0.0) canvas.line(f.toPixel(f.x_lo, 0.0), f.toPixel(f.x_hi, 0.0), 1.0, style.axes.withAlpha(0.6f));
  // Each zone's name at the band's right end, or its left end when a curve
  // crosses the name there.
  std::vector<Vec2> curve_points;
  for (const auto& s : steps) {
    for (std::size_t h = 0; h < s.humans.size(); ++h) {
      const double d = centreDistance(s, h);
      curve_points.push_back(f.toPixel(s.time, d));
      curve_points.push_back(f.toPixel(s.time, d - info.robot_radius - s.humans[h].radius));
    }
  }
  auto crossed = [&](const Box& b) {
    const Box wide{b.min - Vec2(3, 3), b.max + Vec2(3, 3)};
    return std::any_of(curve_points.begin(), curve_points.end(), [&](const Vec2& p) {
      return p.x() >= wide.min.x() && p.x() <= wide.max.x() && p.y() >= wide.min.y() && p.y() <= wide.max.y();
    });
  };
  const double zone_px = 0.85 * fp;
  for (const auto& z : zones) {
    const double to = std::min(z.to, f.y_hi), from = std::max(z.from, f.y_lo);
    if (to - from < 0.02 * (f.y_hi - f.y_lo)) continue;
    const double baseline = f.toPixel(f.x_hi, 0.5 * (from + to)).y() + 0.35 * zone_px;
    Box at = canvas.textBox(f.max_px.x() - 8.0, baseline, z.name, zone_px, TextAlign::Right);
    const Box left = canvas.textBox(f.min_px.x() + 8.0, baseline, z.name, zone_px);
    if (crossed(at) && !crossed(left)) at = left;
    canvas.text(at.min.x(), baseline, z.name, zone_px, Color{0.35f, 0.30f, 0.28f, 1.0f});
  }

  // Per person: the centre distance solid, the clearance dashed.
  for (std::size_t h = 0; h < people; ++h) {
    std::vector<Vec2> distance, clearance;
    for (const auto& s : steps) {
      const double d = centreDistance(s, h);
      distance.push_back(f.toPixel(s.time, d));
      clearance.push_back(f.toPixel(s.time, d - info.robot_radius - s.humans[h].radius));
    }
    canvas.polyline(clearance, 1.6, categoryColor(h), false, 5.0);
    canvas.polyline(distance, 2.2, categoryColor(h));
  }

  // The closest approach: a vertical line at its time, a marker on the curve.
  if (layout.closest.person >= 0) {
    const Vec2 top = f.toPixel(layout.closest.time, f.y_hi), bottom = f.toPixel(layout.closest.time, f.y_lo);
    canvas.line(top, bottom, 1.2, style.closest, 4.0);
    canvas.disc(layout.closest_px, 5.5, style.closest);
    canvas.circle(layout.closest_px, 5.5, 1.2, style.axes);
  }
  canvas.unclip();
  drawAxes(canvas, f, layout.x_ticks, layout.y_ticks, AxisLabels{"time [s]", "distance [m]"}, fp, style.axes);
  if (layout.closest.person >= 0) {
    LabelPlacer placer(f.box());
    placer.avoidPoint(layout.closest_px, 7.0);
    const std::string note = closestNote(layout.closest);
    const Box b = placer.place(canvas, layout.closest_px, 10.0, note, fp);
    canvas.rect(b.min - Vec2(2, 1), b.max + Vec2(2, 1), Color{1, 1, 1, 0.85f});
    canvas.text(b.min.x(), b.max.y() - canvas.measure(note, fp).descent, note, fp, style.closest);
  }
  if (people == 0) {
    canvas.text(0.5 * (f.min_px.x() + f.max_px.x()), 0.5 * (f.min_px.y() + f.max_px.y()), "no people in this scenario",
                fp, style.axes, TextAlign::Center);
  }

  // Legend swatches: people by colour, then the line styles and the marker.
  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    const Box& b = layout.legend[i].swatch;
    const Vec2 left(b.min.x(), 0.5 * (b.min.y() + b.max.y())), right(b.max.x(), left.y());
    if (i < people) canvas.rect(b.min, b.max, categoryColor(i));
    else if (i == people) canvas.line(left, right, 2.2, style.axes);
    else if (i == people + 1) canvas.line(left, right, 1.6, style.axes, 4.0);
    else canvas.disc(0.5 * (left + right), 5.0, style.closest);
  }
  drawLegendLabels(canvas, layout.legend, fp, style.axes);
  canvas.text(f.min_px.x(), 12.0 + 1.2 * fp, title(info), 1.2 * fp, style.axes);
}

}  // namespace lookout::render
