// Box plots with the runs as a strip of dots (see distribution_plot.hpp):
// bands, grid and boxes through GL, then the text on the read-back image.

#include "render/distribution_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "render/gl_context.hpp"
#include "render/png_io.hpp"
#include "sim/input_error.hpp"

namespace lookout::render {

namespace {

// A fixed offset in [-1, 1] for value i of a box: splitmix64's finaliser of
// the three indices, so dots of different boxes do not line up alike.
double jitter(int group, int series, std::size_t i) {
  std::uint64_t z = (static_cast<std::uint64_t>(group) << 42) ^ (static_cast<std::uint64_t>(series) << 21) ^ i;
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return 2.0 * static_cast<double>(z >> 11) / static_cast<double>(1ull << 53) - 1.0;
}

struct SeriesColors {
  Color fill, line, dot;
};

SeriesColors colorsOf(int color_index, const DistributionStyle& style) {
  const Color base = seriesColor(color_index, style);
  return {mix(base, Color{1, 1, 1, 1}, style.fill_lighten), mix(base, Color{0, 0, 0, 1}, style.outline_darken),
          base.withAlpha(style.dot_alpha)};
}

// One box: fill, whiskers with caps, the runs as dots, then outline and
// median over the dots so that they stay readable.
void drawBox(const Painter& painter, const PlotFrame& frame, const DistributionBox& box,
             const std::vector<double>& values, const BoxStats& stats, const DistributionStyle& style) {
  const SeriesColors colors = colorsOf(box.color_index, style);
  const double x = box.center_px, hw = box.half_width_px;
  auto y = [&](double v) { return frame.toPixel(0.0, v).y(); };
  const Vec2 top_left(x - hw, y(stats.q3)), bottom_right(x + hw, y(stats.q1));
  painter.rect(top_left, bottom_right, colors.fill);

  LineBatch whiskers;
  whiskers.add({x, y(stats.q3)}, {x, y(stats.whisker_high)}, colors.line);
  whiskers.add({x, y(stats.q1)}, {x, y(stats.whisker_low)}, colors.line);
  whiskers.add({x - 0.5 * hw, y(stats.whisker_high)}, {x + 0.5 * hw, y(stats.whisker_high)}, colors.line);
  whiskers.add({x - 0.5 * hw, y(stats.whisker_low)}, {x + 0.5 * hw, y(stats.whisker_low)}, colors.line);
  painter.lines(whiskers, 1.3);

  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    const double dx = jitter(box.group, box.series, i) * style.jitter_fraction * hw;
    painter.disc({x + dx, y(values[i])}, style.dot_radius_px, colors.dot);
  }

  painter.polyline({top_left, {bottom_right.x(), top_left.y()}, bottom_right, {top_left.x(), bottom_right.y()}}, 1.4,
                   colors.line, true);
  painter.line({x - hw, y(stats.median)}, {x + hw, y(stats.median)}, 3.0, colors.line);
}

void drawLegendSwatches(const Painter& painter, const DistributionLayout& layout, const DistributionStyle& style) {
  const double s = 0.9 * style.font_px;
  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    const SeriesColors colors = colorsOf(static_cast<int>(i), style);
    const Vec2 a = layout.legend_at[i], b = a + Vec2(s, s);
    painter.rect(a, b, colors.fill);
    painter.polyline({a, {b.x(), a.y()}, b, {a.x(), b.y()}}, 1.2, colors.line, true);
    painter.disc(0.5 * (a + b), style.dot_radius_px, colors.dot);
  }
}

}  // namespace

Image distributionPlot(const DistributionPlot& plot, const DistributionStyle& style) {
  const DistributionLayout layout = distributionLayout(plot, style);
  const PlotFrame& frame = layout.frame;
  const Ticks no_x_ticks{{}, 1.0};  // groups are labelled instead

  std::vector<BoxStats> stats;
  for (const auto& box : layout.boxes) stats.push_back(boxStats(plot.groups[box.group].series[box.series].values));

  GlContext gl(GlContextConfig{layout.width, layout.height, style.samples, Antialiasing::Auto});
  gl.beginFrame(Color{1, 1, 1, 1});
  const Painter painter(gl);

  // Every other group on a light band, so that groups read as blocks.
  double offset = 0.0;
  for (std::size_t g = 0; g < plot.groups.size(); ++g) {
    const double span = std::max<std::size_t>(1, plot.groups[g].series.size()) + 1.0;
    if (g % 2 == 1) {
      painter.rect(frame.toPixel(offset, frame.y_hi), frame.toPixel(offset + span, frame.y_lo), style.group_band);
    }
    offset += span;
  }
  drawGrid(painter, frame, no_x_ticks, layout.y_ticks, style.grid);
  for (std::size_t b = 0; b < layout.boxes.size(); ++b) {
    const auto& box = layout.boxes[b];
    if (stats[b].n > 0) drawBox(painter, frame, box, plot.groups[box.group].series[box.series].values, stats[b], style);
  }
  drawLegendSwatches(painter, layout, style);
  drawAxes(painter, frame, no_x_ticks, layout.y_ticks, style.axes);

  Image image;
  gl.readBack(image);
  Font font(style.font_path);
  drawAxisText(image, font, frame, no_x_ticks, layout.y_ticks, AxisLabels{"", "", plot.y_label}, style.font_px,
               style.axes);
  // The title centred over the data, or as near as keeps it inside the image.
  const int title_px = static_cast<int>(std::lround(1.2 * style.font_px));
  const double title_half = 0.5 * font.measure(plot.title, title_px).width + 6.0;
  const double mid_x = 0.5 * (frame.min_px.x() + frame.max_px.x());
  const double title_x = std::max(title_half, std::min(mid_x, layout.width - title_half));
  font.draw(image, title_x, layout.title_baseline, plot.title, title_px, style.axes, TextAlign::Center);
  const double swatch = 0.9 * style.font_px;
  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    const Vec2 at = layout.legend_at[i];
    font.draw(image, at.x() + swatch + 0.4 * style.font_px, at.y() + 0.5 * swatch + 0.36 * style.font_px,
              layout.legend[i], style.font_px, style.axes);
  }
  const double mid_y = 0.5 * (frame.min_px.y() + frame.max_px.y());
  if (plot.groups.empty()) font.draw(image, mid_x, mid_y, "no data", style.font_px, style.note, TextAlign::Center);
  for (std::size_t b = 0; b < layout.boxes.size(); ++b) {
    const double x = layout.boxes[b].center_px;
    if (stats[b].n == 0) font.draw(image, x, mid_y, "n/a", layout.note_px, style.note, TextAlign::Center);
    font.draw(image, x, layout.count_baseline, "n=" + std::to_string(stats[b].n), layout.note_px, style.note,
              TextAlign::Center);
  }
  for (std::size_t g = 0; g < plot.groups.size(); ++g) {
    font.draw(image, layout.group_center_px[g], layout.group_baseline, plot.groups[g].label, style.font_px,
              style.axes, TextAlign::Center);
  }
  return image;
}

void writeDistributionPlot(const DistributionPlot& plot, const std::string& png_path,
                           const DistributionStyle& style) {
  namespace fs = std::filesystem;
  const Image image = distributionPlot(plot, style);  // drawn before any file is touched
  const fs::path target(png_path);
  std::error_code error;
  if (target.has_parent_path()) {
    fs::create_directories(target.parent_path(), error);
    if (error || !fs::is_directory(target.parent_path())) {
      throw sim::InputError(png_path, 0, "", "the plot's folder cannot be created");
    }
  }
  // Written beside the target and renamed, so that a failed write leaves no half file.
  const fs::path partial = target.string() + ".partial";
  try {
    writePng(partial.string(), image, 6);
  } catch (const std::runtime_error&) {
    fs::remove(partial, error);
    throw sim::InputError(png_path, 0, "", "the plot cannot be written");
  }
  fs::rename(partial, target, error);
  if (error) {
    fs::remove(partial, error);
    throw sim::InputError(png_path, 0, "", "the plot cannot be written");
  }
}

}  // namespace lookout::render
