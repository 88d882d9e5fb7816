#pragma once
// A distribution plot for sweeps over many episodes: box plots with every run
// overlaid as a strip of dots. Groups (e.g. scenarios) stand side by side
// along x, one box per series (e.g. planner profile) within a group; a series
// label keeps its colour in every group. Drawn with Cairo like the run's
// figures (see canvas.hpp): PNG, SVG or PDF by the file's extension, no GL.
//
// Determinism: the dots' horizontal jitter is a hash of the group, series and
// value index, never a random generator, so the same data give the same PNG
// byte for byte.

#include <string>
#include <vector>

#include "lookout/render/image.hpp"
#include "lookout/render/plot_axes.hpp"
#include "lookout/render/canvas.hpp"

namespace lookout::render {

struct DistributionSeries {
  std::string label;           // e.g. a planner profile; names the colour
  std::vector<double> values;  // one per run; non-finite values are left out
};

struct DistributionGroup {
  std::string label;  // e.g. a scenario, written under the group
  std::vector<DistributionSeries> series;
};

struct DistributionPlot {
  std::string title;    // e.g. "Minimum human distance (centre to centre)"
  std::string y_label;  // e.g. "m"
  std::vector<DistributionGroup> groups;
};

// Eight colours told apart easily in print: matplotlib's tab10, the first
// eight (blue, orange, green, red, purple, brown, pink, grey).
std::vector<Color> defaultPalette();

struct DistributionStyle {
  int width_px = 0;  // 0: from the number of boxes and the labels, at least min_width_px (a fixed width may crowd them)
  int min_width_px = 640;
  int height_px = 520;
  int font_px = 15;
  std::string font_path = kDefaultFontPath;
  double box_px = 54.0;      // px per box slot when the width is automatic (the box takes box_fraction of it)
  double box_fraction = 0.62;
  double max_box_px = 72.0;  // widest box, when a fixed or minimum width leaves much room
  double dot_radius_px = 2.6;
  float dot_alpha = 0.75f;
  double jitter_fraction = 0.75;  // of the box's half width: dots stay inside the box
  double fill_lighten = 0.72;     // box fill: the series colour mixed this far towards white
  double outline_darken = 0.35;   // outline, whiskers, median: this far towards black
  // One colour per series label, in order of first appearance; more labels
  // than colours cycle.
  std::vector<Color> palette = defaultPalette();
  Color axes{0.1f, 0.1f, 0.1f, 1.0f};
  Color grid{0.85f, 0.85f, 0.87f, 1.0f};
  Color group_band{0.955f, 0.955f, 0.965f, 1.0f};  // behind every other group
  Color note{0.40f, 0.40f, 0.40f, 1.0f};           // "n=K" and "n/a"
};

// The numbers a box shows. Quartiles by linear interpolation between order
// statistics (numpy's default rule); whiskers at the most extreme values
// within 1.5 IQR of the box; the values beyond them are outliers (sorted).
struct BoxStats {
  int n = 0;  // finite values
  double min = 0.0, q1 = 0.0, median = 0.0, q3 = 0.0, max = 0.0;
  double whisker_low = 0.0, whisker_high = 0.0;
  std::vector<double> outliers;
};

// Non-finite values are dropped; n = 0 (and all numbers 0) when none is left.
BoxStats boxStats(std::vector<double> values);

// Where things go, for drawing and for tests.
struct DistributionBox {
  int group = 0;
  int series = 0;       // index into the group's series
  int color_index = 0;  // index into legend (and the palette, cycling)
  double center_px = 0.0;
  double half_width_px = 0.0;  // of the box; the dots stay within it
};

struct DistributionLayout {
  int width = 0, height = 0;
  // x in box slots (group g spans its boxes plus half a slot each side),
  // y in data units over the finite values' range padded 8 %.
  PlotFrame frame;
  Ticks y_ticks;
  std::vector<double> group_center_px;
  std::vector<DistributionBox> boxes;  // group by group, series in order
  std::vector<std::string> legend;     // series labels in order of first appearance
  std::vector<Vec2> legend_at;         // each legend swatch's top-left corner (px)
  double title_baseline = 0.0;         // px
  double count_baseline = 0.0;         // px, the "n=K" notes under the boxes
  double group_baseline = 0.0;         // px, the group labels
  int note_px = 0;                     // font size of the notes
};

// Throws std::runtime_error when the font cannot be read (text is measured).
DistributionLayout distributionLayout(const DistributionPlot& plot, const DistributionStyle& style = {});

// The colour of legend entry i.
Color seriesColor(int color_index, const DistributionStyle& style = {});

Image distributionPlot(const DistributionPlot& plot, const DistributionStyle& style = {});

// Writes the figure (PNG, SVG or PDF by the name's extension; its folder
// created as needed), whole or not at all. Throws sim::InputError when the
// folder cannot be created or the file cannot be written.
void writeDistributionPlot(const DistributionPlot& plot, const std::string& path,
                           const DistributionStyle& style = {});

}  // namespace lookout::render
