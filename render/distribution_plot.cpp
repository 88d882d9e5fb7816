// Box plots with the runs as a strip of dots (see distribution_plot.hpp),
// drawn on a Canvas.

#include "lookout/render/distribution_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "lookout/render/figure_file.hpp"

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
void drawBox(Canvas& canvas, const PlotFrame& frame, const DistributionBox& box, const std::vector<double>& values,
             const BoxStats& stats, const DistributionStyle& style) {
  const SeriesColors colors = colorsOf(box.color_index, style);
  const double x = box.center_px, hw = box.half_width_px;
  auto y = [&](double v) { return frame.toPixel(0.0, v).y(); };
  const Vec2 top_left(x - hw, y(stats.q3)), bottom_right(x + hw, y(stats.q1));
  canvas.rect(top_left, bottom_right, colors.fill);

  canvas.line({x, y(stats.q3)}, {x, y(stats.whisker_high)}, 1.3, colors.line);
  canvas.line({x, y(stats.q1)}, {x, y(stats.whisker_low)}, 1.3, colors.line);
  canvas.line({x - 0.5 * hw, y(stats.whisker_high)}, {x + 0.5 * hw, y(stats.whisker_high)}, 1.3, colors.line);
  canvas.line({x - 0.5 * hw, y(stats.whisker_low)}, {x + 0.5 * hw, y(stats.whisker_low)}, 1.3, colors.line);

  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) continue;
    const double dx = jitter(box.group, box.series, i) * style.jitter_fraction * hw;
    canvas.disc({x + dx, y(values[i])}, style.dot_radius_px, colors.dot);
  }

  canvas.rectOutline(top_left, bottom_right, 1.4, colors.line);
  canvas.line({x - hw, y(stats.median)}, {x + hw, y(stats.median)}, 3.0, colors.line);
}

void drawLegendSwatches(Canvas& canvas, const DistributionLayout& layout, const DistributionStyle& style) {
  const double s = 0.9 * style.font_px;
  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    const SeriesColors colors = colorsOf(static_cast<int>(i), style);
    const Vec2 a = layout.legend_at[i], b = a + Vec2(s, s);
    canvas.rect(a, b, colors.fill);
    canvas.rectOutline(a, b, 1.2, colors.line);
    canvas.disc(0.5 * (a + b), style.dot_radius_px, colors.dot);
  }
}

void drawDistribution(Canvas& canvas, const DistributionPlot& plot, const DistributionLayout& layout,
                      const DistributionStyle& style) {
  const PlotFrame& frame = layout.frame;
  const Ticks no_x_ticks{{}, 1.0};  // groups are labelled instead
  std::vector<BoxStats> stats;
  for (const auto& box : layout.boxes) stats.push_back(boxStats(plot.groups[box.group].series[box.series].values));
  canvas.fill(Color{1, 1, 1, 1});

  // Every other group on a light band, so that groups read as blocks.
  double offset = 0.0;
  for (std::size_t g = 0; g < plot.groups.size(); ++g) {
    const double span = std::max<std::size_t>(1, plot.groups[g].series.size()) + 1.0;
    if (g % 2 == 1) {
      canvas.rect(frame.toPixel(offset, frame.y_hi), frame.toPixel(offset + span, frame.y_lo), style.group_band);
    }
    offset += span;
  }
  drawGrid(canvas, frame, no_x_ticks, layout.y_ticks, style.grid);
  for (std::size_t b = 0; b < layout.boxes.size(); ++b) {
    const auto& box = layout.boxes[b];
    if (stats[b].n > 0) drawBox(canvas, frame, box, plot.groups[box.group].series[box.series].values, stats[b], style);
  }
  drawLegendSwatches(canvas, layout, style);
  drawAxes(canvas, frame, no_x_ticks, layout.y_ticks, AxisLabels{"", plot.y_label}, style.font_px, style.axes);

  // The title centred over the data, or as near as keeps it inside the figure.
  const double title_px = std::lround(1.2 * style.font_px);
  const double title_half = 0.5 * canvas.measure(plot.title, title_px).width + 6.0;
  const double mid_x = 0.5 * (frame.min_px.x() + frame.max_px.x());
  const double title_x = std::max(title_half, std::min(mid_x, layout.width - title_half));
  canvas.text(title_x, layout.title_baseline, plot.title, title_px, style.axes, TextAlign::Center);
  const double swatch = 0.9 * style.font_px;
  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    const Vec2 at = layout.legend_at[i];
    canvas.text(at.x() + swatch + 0.4 * style.font_px, at.y() + 0.5 * swatch + 0.36 * style.font_px, layout.legend[i],
                style.font_px, style.axes);
  }
  const double mid_y = 0.5 * (frame.min_px.y() + frame.max_px.y());
  if (plot.groups.empty()) canvas.text(mid_x, mid_y, "no data", style.font_px, style.note, TextAlign::Center);
  for (std::size_t b = 0; b < layout.boxes.size(); ++b) {
    const double x = layout.boxes[b].center_px;
    if (stats[b].n == 0) canvas.text(x, mid_y, "n/a", layout.note_px, style.note, TextAlign::Center);
    canvas.text(x, layout.count_baseline, "n=" + std::to_string(stats[b].n), layout.note_px, style.note,
                TextAlign::Center);
  }
  for (std::size_t g = 0; g < plot.groups.size(); ++g) {
    canvas.text(layout.group_center_px[g], layout.group_baseline, plot.groups[g].label, style.font_px, style.axes,
                TextAlign::Center);
  }
}

}  // namespace

Image distributionPlot(const DistributionPlot& plot, const DistributionStyle& style) {
  const DistributionLayout layout = distributionLayout(plot, style);
  return rasterFigure(layout.width, layout.height,
                      [&](Canvas& canvas) { drawDistribution(canvas, plot, layout, style); }, style.font_path);
}

void writeDistributionPlot(const DistributionPlot& plot, const std::string& path, const DistributionStyle& style) {
  const DistributionLayout layout = distributionLayout(plot, style);
  writeFigure(path, layout.width, layout.height,
              [&](Canvas& canvas) { drawDistribution(canvas, plot, layout, style); }, style.font_path);
}

}  // namespace lookout::render
