// Where the boxes, labels and legend of a distribution plot go (see
// distribution_plot.hpp). The x axis counts box slots: each group takes one
// slot per series plus half a slot of space on either side, so that groups
// stand apart without separators. With an automatic width a slot is
// style.box_px wide, or wider when a group's label would not fit under it.

#include <algorithm>
#include <cmath>
#include <string>

#include "lookout/render/distribution_plot.hpp"
#include "lookout/render/colormap.hpp"
#include "lookout/render/figure_file.hpp"

namespace lookout::render {

namespace {

int slotsOf(const DistributionGroup& group) { return std::max<int>(1, static_cast<int>(group.series.size())); }

int smallPx(const DistributionStyle& style) { return std::max(9, style.font_px - 3); }

// Series labels in order of first appearance: the legend, and the colours.
std::vector<std::string> legendLabels(const DistributionPlot& plot) {
  std::vector<std::string> labels;
  for (const auto& group : plot.groups) {
    for (const auto& series : group.series) {
      if (std::find(labels.begin(), labels.end(), series.label) == labels.end()) labels.push_back(series.label);
    }
  }
  return labels;
}

// The finite values' range padded 8 % each side; 0..1 when there are none.
void yRange(const DistributionPlot& plot, double& lo, double& hi) {
  lo = INFINITY;
  hi = -INFINITY;
  for (const auto& group : plot.groups) {
    for (const auto& series : group.series) {
      for (double v : series.values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  if (!(lo <= hi)) {
    lo = 0.0;
    hi = 1.0;
    return;
  }
  const double span = hi - lo;
  const double pad = span > 0.0 ? 0.08 * span : lo != 0.0 ? 0.08 * std::abs(lo) : 1.0;
  lo -= pad;
  hi += pad;
}

}  // namespace

std::vector<Color> defaultPalette() {
  std::vector<Color> palette;
  for (std::size_t i = 0; i < 8; ++i) palette.push_back(categoryColor(i));
  return palette;
}

Color seriesColor(int color_index, const DistributionStyle& style) {
  if (style.palette.empty()) return style.axes;
  return style.palette[static_cast<std::size_t>(color_index) % style.palette.size()];
}

namespace {

DistributionLayout layoutOn(Canvas& font, const DistributionPlot& plot, const DistributionStyle& style) {
  const double fp = style.font_px;
  const int small_px = smallPx(style);
  const int title_px = static_cast<int>(std::lround(1.2 * fp));
  DistributionLayout layout;
  layout.legend = legendLabels(plot);

  // Vertical: the y ticks' labels decide the left margin.
  PlotFrame& frame = layout.frame;
  yRange(plot, frame.y_lo, frame.y_hi);
  layout.y_ticks = niceTicks(frame.y_lo, frame.y_hi, 6);
  double widest_tick = 0.0;
  for (double y : layout.y_ticks.values) {
    widest_tick = std::max(widest_tick, font.measure(tickLabel(y, layout.y_ticks.step), style.font_px).width);
  }
  // drawAxes puts the y label's baseline 6 + 1.1 font_px + the widest tick label left of the frame.
  const double left = std::max(60.0, 12.0 + 2.6 * fp + widest_tick), right = 24.0;

  // Horizontal: slots wide enough for the group labels and the "n=K" notes.
  int slots_total = 0;  // boxes plus one slot of space per group (half each side)
  double slot_px = style.box_px;
  for (const auto& group : plot.groups) {
    const int slots = slotsOf(group);
    slots_total += slots + 1;
    slot_px = std::max(slot_px, (font.measure(group.label, style.font_px).width + 0.8 * fp) / (slots + 1));
    for (const auto& series : group.series) {
      const int n = static_cast<int>(std::count_if(series.values.begin(), series.values.end(),
                                                   [](double v) { return std::isfinite(v); }));
      slot_px = std::max(slot_px, font.measure("n=" + std::to_string(n), small_px).width + 8.0);
    }
  }
  const double units = std::max(1, slots_total);
  if (style.width_px > 0) {
    layout.width = style.width_px;
  } else {
    const double title_w = font.measure(plot.title, title_px).width + 2.0 * fp;
    layout.width = static_cast<int>(std::ceil(std::max({static_cast<double>(style.min_width_px),
                                                         left + units * slot_px + right, title_w})));
  }
  layout.height = style.height_px;
  frame.min_px.x() = left;
  frame.max_px.x() = std::max(left + 1.0, layout.width - right);
  frame.x_lo = 0.0;
  frame.x_hi = units;
  slot_px = (frame.max_px.x() - frame.min_px.x()) / units;
  const double half_width = std::min(0.5 * style.box_fraction * slot_px, 0.5 * style.max_box_px);

  // Boxes and group centres, in slots mapped to px.
  double offset = 0.0;
  for (std::size_t g = 0; g < plot.groups.size(); ++g) {
    const auto& group = plot.groups[g];
    const int slots = slotsOf(group);
    layout.group_center_px.push_back(frame.toPixel(offset + 0.5 * (slots + 1), 0.0).x());
    for (std::size_t s = 0; s < group.series.size(); ++s) {
      DistributionBox box;
      box.group = static_cast<int>(g);
      box.series = static_cast<int>(s);
      box.color_index = static_cast<int>(
          std::find(layout.legend.begin(), layout.legend.end(), group.series[s].label) - layout.legend.begin());
      box.center_px = frame.toPixel(offset + 1.0 + s, 0.0).x();
      box.half_width_px = half_width;
      layout.boxes.push_back(box);
    }
    offset += slots + 1;
  }

  // Top: the title, then the legend right-aligned above the data, in as many
  // rows as it needs.
  layout.title_baseline = plot.title.empty() ? 4.0 : 8.0 + 0.95 * title_px;
  const double swatch = 0.9 * fp, row_h = 1.5 * fp, item_gap = 1.2 * fp;
  std::vector<std::vector<int>> rows(1);
  std::vector<double> row_width(1, 0.0);
  std::vector<double> item_width;
  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    item_width.push_back(swatch + 0.4 * fp + font.measure(layout.legend[i], style.font_px).width);
    const double with_item = row_width.back() + (rows.back().empty() ? 0.0 : item_gap) + item_width.back();
    if (!rows.back().empty() && with_item > frame.max_px.x() - frame.min_px.x()) {
      rows.emplace_back();
      row_width.push_back(0.0);
    }
    row_width.back() += (rows.back().empty() ? 0.0 : item_gap) + item_width.back();
    rows.back().push_back(static_cast<int>(i));
  }
  layout.legend_at.resize(layout.legend.size());
  const double legend_top = layout.title_baseline + 0.7 * fp;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double x = frame.max_px.x() - row_width[r];
    for (int i : rows[r]) {
      layout.legend_at[i] = {x, legend_top + r * row_h};
      x += item_width[i] + item_gap;
    }
  }
  const int legend_rows = layout.legend.empty() ? 0 : static_cast<int>(rows.size());
  frame.min_px.y() = legend_top + (legend_rows > 0 ? (legend_rows - 1) * row_h + swatch : 0.0) + 0.9 * fp;

  // Bottom: a row of "n=K" notes, then the group labels.
  frame.max_px.y() = std::max(frame.min_px.y() + 1.0, layout.height - (small_px + 2.9 * fp + 6.0));
  layout.count_baseline = frame.max_px.y() + 0.5 * fp + small_px;
  layout.group_baseline = layout.count_baseline + 0.45 * fp + fp;
  layout.note_px = small_px;
  return layout;
}

}  // namespace

DistributionLayout distributionLayout(const DistributionPlot& plot, const DistributionStyle& style) {
  DistributionLayout layout;
  withMeasuringCanvas(style.font_path, [&](Canvas& canvas) { layout = layoutOn(canvas, plot, style); });
  return layout;
}

}  // namespace lookout::render
