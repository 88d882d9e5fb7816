// path.png: the robot's path over the map, coloured by time, with a colour
// bar (see plots.hpp).

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "render/colormap.hpp"
#include "render/gl_context.hpp"
#include "render/map_layer.hpp"
#include "render/plot_axes.hpp"
#include "render/plots.hpp"
#include "render/scene_renderer.hpp"
#include "render/triangulate.hpp"

namespace lookout::render {

namespace {

struct Layout {
  double left = 80, right = 150, top = 50, bottom = 70;
};

}  // namespace

Image pathPlot(const std::vector<scenarios::StepRecord>& steps, const scenarios::EpisodeInfo& info,
               const PlotStyle& style) {
  if (steps.empty()) throw std::invalid_argument("pathPlot: no recorded steps");
  const WorldBox box = sceneBox(info);
  const Layout m;
  // The data area keeps the map's aspect ratio.
  const double avail_w = style.path_width_px - m.left - m.right;
  const double scale = std::min(avail_w / box.width(), 1.2 * avail_w / box.height());
  const double data_w = box.width() * scale, data_h = box.height() * scale;
  const int width = static_cast<int>(std::ceil(m.left + data_w + m.right));
  const int height = static_cast<int>(std::ceil(m.top + data_h + m.bottom));

  PlotFrame frame;
  frame.min_px = {m.left, m.top};
  frame.max_px = {m.left + data_w, m.top + data_h};
  frame.x_lo = box.min.x();
  frame.x_hi = box.max.x();
  frame.y_lo = box.min.y();
  frame.y_hi = box.max.y();
  const Camera camera = Camera::fitRect(box, frame.min_px, frame.max_px, width, height);

  const double t0 = steps.front().time, t1 = steps.back().time;
  const double span = t1 > t0 ? t1 - t0 : 1.0;
  auto timeOf = [&](double t) { return (t - t0) / span; };

  GlContext gl(GlContextConfig{width, height, style.samples, Antialiasing::Auto});
  gl.beginFrame(Color{1, 1, 1, 1});
  const Painter painter(gl);
  if (info.grid) {
    const MapLayer map(*info.grid, style.map);  // the texture lives only as long as this plot
    map.draw(camera);
  }
  for (const auto& wall : info.walls) {
    std::vector<Vec2> corners;
    for (const Vec2& p : triangulate(wall)) corners.push_back(camera.toPixel(p));
    painter.triangles(corners, style.wall);
  }

  // Humans' paths, thin and grey, under the robot's.
  const std::size_t humans = steps.front().humans.size();
  for (std::size_t h = 0; h < humans; ++h) {
    std::vector<Vec2> points;
    for (const auto& s : steps) {
      if (h < s.humans.size() && s.humans[h].active) points.push_back(camera.toPixel(s.humans[h].position));
    }
    painter.polyline(points, 1.2, style.human_path);
  }

  // Footprints at regular times, then the path itself.
  double next_print = t0;
  for (const auto& s : steps) {
    if (style.footprint_every_s <= 0.0 || s.time + 1e-9 < next_print) continue;
    painter.circle(camera.toPixel(s.robot.position()), info.robot_radius * scale, 1.2,
                   timeColor(timeOf(s.time)).withAlpha(0.8f));
    next_print += style.footprint_every_s;
  }
  LineBatch path;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    path.add(camera.toPixel(steps[i - 1].robot.position()), camera.toPixel(steps[i].robot.position()),
             timeColor(timeOf(steps[i - 1].time)), timeColor(timeOf(steps[i].time)));
  }
  painter.lines(path, 3.0);
  painter.disc(camera.toPixel(steps.front().robot.position()), 5.0, timeColor(0.0));
  const Vec2 goal = camera.toPixel(info.goal.position());
  painter.line(goal - Vec2(6, 6), goal + Vec2(6, 6), 2.5, style.axes);
  painter.line(goal - Vec2(6, -6), goal + Vec2(6, -6), 2.5, style.axes);

  // Colour bar: time runs bottom (start) to top (end).
  const Vec2 bar_min(frame.max_px.x() + 30.0, frame.min_px.y());
  const Vec2 bar_max(bar_min.x() + 18.0, frame.max_px.y());
  const int bands = 64;
  for (int k = 0; k < bands; ++k) {
    const double y_top = bar_max.y() - (k + 1) * (bar_max.y() - bar_min.y()) / bands;
    const double y_bottom = bar_max.y() - k * (bar_max.y() - bar_min.y()) / bands;
    painter.gradientRect({bar_min.x(), y_top}, {bar_max.x(), y_bottom}, timeColor((k + 1.0) / bands),
                         timeColor(static_cast<double>(k) / bands));
  }
  painter.polyline({bar_min, {bar_max.x(), bar_min.y()}, bar_max, {bar_min.x(), bar_max.y()}}, 1.0, style.axes, true);
  const Ticks bar_ticks = niceTicks(t0, t0 + span, 5);
  LineBatch bar_marks;
  auto barY = [&](double t) { return bar_max.y() - timeOf(t) * (bar_max.y() - bar_min.y()); };
  for (double t : bar_ticks.values) bar_marks.add({bar_max.x(), barY(t)}, {bar_max.x() + 5.0, barY(t)}, style.axes);
  painter.lines(bar_marks, 1.0);

  const Ticks xt = niceTicks(frame.x_lo, frame.x_hi, std::max(3, static_cast<int>(data_w / 90.0)));
  const Ticks yt = niceTicks(frame.y_lo, frame.y_hi, std::max(3, static_cast<int>(data_h / 90.0)));
  drawAxes(painter, frame, xt, yt, style.axes);

  Image image;
  gl.readBack(image);
  Font font(style.font_path);
  const std::string title = "robot path: " + (info.scenario_name.empty() ? std::string("run") : info.scenario_name) +
                            (info.planner.empty() ? "" : " (" + info.planner + ")");
  drawAxisText(image, font, frame, xt, yt, AxisLabels{title, "x [m]", "y [m]"}, style.font_px, style.axes);
  int widest = 0;
  for (double t : bar_ticks.values) {
    const std::string label = tickLabel(t, bar_ticks.step);
    widest = std::max(widest, font.measure(label, style.font_px).width);
    font.draw(image, bar_max.x() + 9.0, barY(t) + 0.35 * style.font_px, label, style.font_px, style.axes);
  }
  font.drawVertical(image, bar_max.x() + 16.0 + widest + style.font_px, 0.5 * (bar_min.y() + bar_max.y()),
                    "time [s]", style.font_px, style.axes);
  return image;
}

}  // namespace lookout::render
