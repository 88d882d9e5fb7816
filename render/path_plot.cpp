// path.*: the map, the robot's path and the people's tracks coloured by time,
// the closest approach marked on both tracks (see plots.hpp).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lookout/render/colormap.hpp"
#include "lookout/render/label_placer.hpp"
#include "lookout/render/plots.hpp"
#include "lookout/render/scene_renderer.hpp"

namespace lookout::render {

namespace {

constexpr double kLeft = 72, kTop = 44, kRight = 120;

enum Entry { RobotPath, PersonTrack, RobotStart, PersonStart, Goal, Closest };

std::string title(const scenarios::EpisodeInfo& info) {
  return "path: " + (info.scenario_name.empty() ? std::string("run") : info.scenario_name) +
         (info.planner.empty() ? "" : " (" + info.planner + ")");
}

std::string closestNote(const ClosestApproach& c) {
  char text[96];
  std::snprintf(text, sizeof text, "closest %.2f m, t = %.1f s", c.distance, c.time);
  return text;
}

// Segments coloured by the time of their ends.
void timeTrack(Canvas& canvas, const std::vector<Vec2>& points, const std::vector<double>& s, double width) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    canvas.line(points[i - 1], points[i], width, timeColor(0.5 * (s[i - 1] + s[i])));
  }
}

void drawSwatch(Canvas& canvas, int entry, const Box& b, const PlotStyle& style) {
  const Vec2 mid = 0.5 * (b.min + b.max);
  const Vec2 left(b.min.x(), mid.y()), right(b.max.x(), mid.y());
  const Color dark = style.axes;
  switch (entry) {
    case RobotPath:
      canvas.line(left, right, style.robot_path_px + 2.0, style.casing);
      canvas.line(left, right, style.robot_path_px, timeColor(0.6));
      break;
    case PersonTrack: canvas.line(left, right, style.human_track_px, timeColor(0.6)); break;
    case RobotStart: canvas.square(mid, 5.0, Color{1, 1, 1, 1}, dark); break;
    case PersonStart:
      canvas.disc(mid, 5.0, Color{1, 1, 1, 1});
      canvas.circle(mid, 5.0, 1.4, dark);
      break;
    case Goal: canvas.cross(mid, 5.5, 2.2, dark); break;
    case Closest:
      canvas.line(left, right, 1.4, style.closest, 3.0);
      canvas.disc(left + Vec2(3.0, 0.0), 3.5, style.closest);
      canvas.disc(right - Vec2(3.0, 0.0), 3.5, style.closest);
      break;
  }
}

std::vector<int> legendEntries(bool people) {
  if (!people) return {RobotPath, RobotStart, Goal};
  return {RobotPath, PersonTrack, RobotStart, PersonStart, Goal, Closest};
}

const char* entryLabel(int entry) {
  switch (entry) {
    case RobotPath: return "robot path";
    case PersonTrack: return "person's track";
    case RobotStart: return "robot start";
    case PersonStart: return "person start";
    case Goal: return "goal";
    case Closest: return "closest approach";
  }
  return "";
}

}  // namespace

PathLayout pathLayout(Canvas& canvas, const std::vector<scenarios::StepRecord>& steps,
                      const scenarios::EpisodeInfo& info, const PlotStyle& style) {
  if (steps.empty()) throw std::invalid_argument("path figure: no recorded steps");
  PathLayout layout;
  const double fp = style.font_px;
  const double data_w = style.path_width_px - kLeft - kRight;
  layout.area = mapArea(sceneBox(info), kLeft, kTop, data_w, 1.3 * data_w);
  const PlotFrame& frame = layout.area.frame;
  const Camera& camera = layout.area.camera;
  layout.width = style.path_width_px;

  // Colour bar right of the map, as tall as it (at least 120 units).
  layout.t0 = steps.front().time;
  layout.t1 = std::max(steps.back().time, layout.t0 + 1e-3);
  const double bar_h = std::max(120.0, frame.max_px.y() - frame.min_px.y());
  layout.colorbar = {{frame.max_px.x() + 24.0, frame.min_px.y()}, {frame.max_px.x() + 40.0, frame.min_px.y() + bar_h}};
  layout.colorbar_ticks = niceTicks(layout.t0, layout.t1, std::max(3, static_cast<int>(bar_h / 60.0)));

  // The closest approach, marked on both tracks.
  layout.closest = closestApproach(steps, info.robot_radius);
  const std::size_t people = steps.front().humans.size();
  LabelPlacer placer(frame.box());
  placer.avoidPoint(camera.toPixel(steps.front().robot.position()), 7.0);
  placer.avoidPoint(camera.toPixel(info.goal.position()), 7.0);
  for (std::size_t h = 0; h < people; ++h) placer.avoidPoint(camera.toPixel(steps.front().humans[h].position), 6.0);
  if (layout.closest.person >= 0) {
    const auto& at = steps[layout.closest.step];
    layout.closest_robot_px = camera.toPixel(at.robot.position());
    layout.closest_person_px = camera.toPixel(at.humans[layout.closest.person].position);
    placer.avoidPoint(layout.closest_robot_px, 6.0);
    placer.avoidPoint(layout.closest_person_px, 6.0);
  }

  // Names at each person's start, then the note by the closest approach.
  for (std::size_t h = 0; h < people; ++h) {
    const Vec2 start = camera.toPixel(steps.front().humans[h].position);
    layout.names.push_back(placer.place(canvas, start, 9.0, personName(info, h), fp));
  }
  layout.labels = layout.names;
  if (layout.closest.person >= 0) {
    const Vec2 mid = 0.5 * (layout.closest_robot_px + layout.closest_person_px);
    layout.labels.push_back(placer.place(canvas, mid, 10.0, closestNote(layout.closest), fp));
  }

  // The legend under the x axis' label.
  for (int e : legendEntries(people > 0)) layout.legend.push_back({entryLabel(e), {}, {}});
  const double legend_top = std::max(frame.max_px.y(), layout.colorbar.max.y()) + 3.6 * fp + 10.0;
  const double bottom = layoutLegend(canvas, layout.legend, frame.max_px.x(), legend_top, layout.width - kLeft - 20.0, fp);
  layout.height = std::ceil(bottom + 14.0);
  return layout;
}

void drawPathPlot(Canvas& canvas, const PathLayout& layout, const std::vector<scenarios::StepRecord>& steps,
                  const scenarios::EpisodeInfo& info, const PlotStyle& style) {
  const double fp = style.font_px;
  const Camera& camera = layout.area.camera;
  const PlotFrame& frame = layout.area.frame;
  const double span = layout.t1 - layout.t0;
  canvas.fill(Color{1, 1, 1, 1});
  drawMap(canvas, layout.area, info.grid, info.walls, style.map);

  canvas.clip(frame.box());
  std::vector<double> s;
  for (const auto& step : steps) s.push_back((step.time - layout.t0) / span);
  // People's tracks, thin, under the robot's path.
  const std::size_t people = steps.front().humans.size();
  for (std::size_t h = 0; h < people; ++h) {
    std::vector<Vec2> points;
    for (const auto& step : steps) points.push_back(camera.toPixel(step.humans[h].position));
    timeTrack(canvas, points, s, style.human_track_px);
  }
  // The robot's path, with a dark casing so that it reads apart from the tracks in grey.
  std::vector<Vec2> path;
  for (const auto& step : steps) path.push_back(camera.toPixel(step.robot.position()));
  canvas.polyline(path, style.robot_path_px + 2.0, style.casing);
  timeTrack(canvas, path, s, style.robot_path_px);

  // Starts and goal.
  const Color white{1, 1, 1, 1};
  for (std::size_t h = 0; h < people; ++h) {
    const Vec2 p = camera.toPixel(steps.front().humans[h].position);
    canvas.disc(p, 5.0, white);
    canvas.circle(p, 5.0, 1.4, style.axes);
  }
  canvas.square(path.front(), 5.0, white, style.axes);
  canvas.cross(camera.toPixel(info.goal.position()), 6.0, 2.4, style.axes);

  // The closest approach: both bodies' outlines, joined, their centres marked.
  if (layout.closest.person >= 0) {
    const auto& at = steps[layout.closest.step];
    const double scale = camera.pixelsPerMeter();
    canvas.line(layout.closest_robot_px, layout.closest_person_px, 1.4, style.closest, 3.0);
    canvas.circle(layout.closest_robot_px, info.robot_radius * scale, 1.6, style.closest);
    canvas.circle(layout.closest_person_px, at.humans[layout.closest.person].radius * scale, 1.6, style.closest);
    canvas.disc(layout.closest_robot_px, 4.0, style.closest);
    canvas.disc(layout.closest_person_px, 4.0, style.closest);
  }
  canvas.unclip();

  // Labels on a light backing, so that they read over tracks and walls.
  const Color backing{1, 1, 1, 0.8f};
  for (std::size_t i = 0; i < layout.labels.size(); ++i) {
    const Box& b = layout.labels[i];
    canvas.rect(b.min - Vec2(2, 1), b.max + Vec2(2, 1), backing);
    const std::string text = i < people ? personName(info, i) : closestNote(layout.closest);
    canvas.text(b.min.x(), b.max.y() - canvas.measure(text, fp).descent, text, fp,
                i < people ? style.axes : style.closest);
  }
  drawMapAxes(canvas, layout.area, fp, style.axes);

  // Colour bar: time runs from the bottom (start) to the top (end).
  const Box& bar = layout.colorbar;
  const int bands = 96;
  const double bar_h = bar.max.y() - bar.min.y();
  for (int k = 0; k < bands; ++k) {
    const double y1 = bar.max.y() - k * bar_h / bands, y0 = bar.max.y() - (k + 1) * bar_h / bands;
    canvas.rect({bar.min.x(), y0 - 0.3}, {bar.max.x(), y1}, timeColor((k + 0.5) / bands));
  }
  canvas.rectOutline(bar.min, bar.max, 1.0, style.axes);
  double widest = 0.0;
  for (double t : layout.colorbar_ticks.values) {
    const double y = bar.max.y() - (t - layout.t0) / span * bar_h;
    canvas.line({bar.max.x(), y}, {bar.max.x() + 4.0, y}, 1.0, style.axes);
    const std::string label = tickLabel(t, layout.colorbar_ticks.step);
    widest = std::max(widest, canvas.measure(label, fp).width);
    canvas.text(bar.max.x() + 7.0, y + 0.35 * fp, label, fp, style.axes);
  }
  canvas.textUp(bar.max.x() + 12.0 + widest + fp, 0.5 * (bar.min.y() + bar.max.y()), "time [s]", fp, style.axes);

  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    drawSwatch(canvas, legendEntries(people > 0)[i], layout.legend[i].swatch, style);
  }
  drawLegendLabels(canvas, layout.legend, fp, style.axes);
  canvas.text(frame.min_px.x(), kTop - 0.8 * fp, title(info), 1.2 * fp, style.axes);
}

}  // namespace lookout::render
