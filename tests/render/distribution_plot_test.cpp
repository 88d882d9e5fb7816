// Box plots with the runs overlaid: the numbers behind a box, worked out by
// hand, then where the boxes land in the image.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "lookout/render/distribution_plot.hpp"
#include "lookout/render/figure_file.hpp"
#include "lookout/render/png_io.hpp"
#include "render_fixture.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::render {
namespace {

namespace fs = std::filesystem;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// ---- boxStats -------------------------------------------------------------

TEST(BoxStatsTest, QuartilesInterpolateBetweenOrderStatistics) {
  // n = 4, position h = (n - 1) p = 3p:
  //   q1: h = 0.75 -> 1 + 0.75 (2 - 1) = 1.75
  //   median: h = 1.5 -> 2 + 0.5 (3 - 2) = 2.5
  //   q3: h = 2.25 -> 3 + 0.25 (4 - 3) = 3.25   (numpy.percentile agrees)
  // IQR 1.5, fences 1.75 - 2.25 = -0.5 and 3.25 + 2.25 = 5.5: all inside.
  const BoxStats s = boxStats({4, 2, 1, 3});  // order does not matter
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  EXPECT_DOUBLE_EQ(s.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 4.0);
  EXPECT_TRUE(s.outliers.empty());
}

TEST(BoxStatsTest, ValuesBeyondOneAndAHalfIqrAreOutliers) {
  // n = 5, h = 4p: q1 at h = 1 -> 2, median at h = 2 -> 3, q3 at h = 3 -> 4.
  // IQR 2, fences 2 - 3 = -1 and 4 + 3 = 7: 100 is beyond, so the upper
  // whisker ends at the largest value inside, 4.
  const BoxStats s = boxStats({1, 2, 3, 4, 100});
  EXPECT_EQ(s.n, 5);
  EXPECT_DOUBLE_EQ(s.q1, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.q3, 4.0);
  EXPECT_DOUBLE_EQ(s.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 4.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_EQ(s.outliers, (std::vector<double>{100.0}));
}

TEST(BoxStatsTest, LowOutliersAreFoundToo) {
  // {-50, 10, 11, 12, 13}: q1 10, median 11, q3 12, IQR 2, fences 7 and 15:
  // -50 is an outlier, the lower whisker ends at 10.
  const BoxStats s = boxStats({13, 12, -50, 11, 10});
  EXPECT_DOUBLE_EQ(s.whisker_low, 10.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 13.0);
  EXPECT_DOUBLE_EQ(s.min, -50.0);
  EXPECT_EQ(s.outliers, (std::vector<double>{-50.0}));
}

TEST(BoxStatsTest, NonFiniteValuesAreDropped) {
  // What is left is {1, 2, 3, 4}: the numbers of the first example.
  const BoxStats s = boxStats({kNaN, 1, kInf, 2, -kInf, 3, 4, kNaN});
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
}

TEST(BoxStatsTest, OneValueIsEveryNumber) {
  const BoxStats s = boxStats({0.7});
  EXPECT_EQ(s.n, 1);
  for (double v : {s.min, s.q1, s.median, s.q3, s.max, s.whisker_low, s.whisker_high}) EXPECT_DOUBLE_EQ(v, 0.7);
}

TEST(BoxStatsTest, NothingLeftGivesNZero) {
  EXPECT_EQ(boxStats({}).n, 0);
  const BoxStats s = boxStats({kNaN, kNaN});
  EXPECT_EQ(s.n, 0);
  EXPECT_TRUE(s.outliers.empty());
}

// ---- the image --------------------------------------------------------------

// Twenty runs per box drawn from a fixed recipe (no generator): a spread
// around a centre that depends on the profile and the scenario.
std::vector<double> runs(double centre, double spread, int salt) {
  std::vector<double> values;
  for (int i = 0; i < 20; ++i) {
    const double u = std::fmod(0.6180339887 * (i + 1) * (salt + 3), 1.0);  // in [0, 1)
    values.push_back(centre + spread * (u - 0.5) + (i == 7 && salt % 3 == 0 ? 3.0 * spread : 0.0));
  }
  return values;
}

DistributionPlot sweepPlot() {
  DistributionPlot plot;
  plot.title = "Minimum human distance (centre to centre)";
  plot.y_label = "m";
  const std::vector<std::string> scenarios = {"door", "corridor", "office"};
  const std::vector<std::string> profiles = {"simple", "smb", "cohan", "cohan-invisible"};
  const double centre[] = {0.58, 0.75, 0.92, 1.25};
  for (std::size_t g = 0; g < scenarios.size(); ++g) {
    DistributionGroup group{scenarios[g], {}};
    for (std::size_t s = 0; s < profiles.size(); ++s) {
      group.series.push_back({profiles[s], runs(centre[s] + 0.1 * g, 0.3, static_cast<int>(4 * g + s))});
    }
    plot.groups.push_back(group);
  }
  return plot;
}

bool near(const Rgba8& p, const Color& c, int tolerance) { return channelDistance(p, toRgba8(c)) <= tolerance; }

Color fillOf(int color_index) {
  const DistributionStyle style;
  return mix(seriesColor(color_index, style), Color{1, 1, 1, 1}, style.fill_lighten);
}

Color lineOf(int color_index) {
  const DistributionStyle style;
  return mix(seriesColor(color_index, style), Color{0, 0, 0, 1}, style.outline_darken);
}

TEST(DistributionPlotTest, SizeFollowsTheNumberOfBoxes) {
  const DistributionPlot plot = sweepPlot();
  const DistributionLayout layout = distributionLayout(plot);
  const Image image = distributionPlot(plot);
  EXPECT_EQ(image.width, layout.width);
  EXPECT_EQ(image.height, 520);
  // 3 groups of 4 boxes, each group with a slot of space: 15 slots of 54 px
  // plus the margins, more than the 640 px minimum.
  EXPECT_GE(layout.width, 15 * 54);
  EXPECT_EQ(layout.boxes.size(), 12u);

  // One box alone stays at the minimum width; a fixed width is kept.
  DistributionPlot one;
  one.groups = {{"door", {{"simple", {1, 2, 3}}}}};
  EXPECT_EQ(distributionPlot(one).width, 640);
  DistributionStyle fixed;
  fixed.width_px = 900;
  fixed.height_px = 400;
  const Image wide = distributionPlot(plot, fixed);
  EXPECT_EQ(wide.width, 900);
  EXPECT_EQ(wide.height, 400);
}

TEST(DistributionPlotTest, BoxesStandInOrderAndOneLabelKeepsOneColour) {
  const DistributionPlot plot = sweepPlot();
  const DistributionLayout layout = distributionLayout(plot);
  EXPECT_EQ(layout.legend, (std::vector<std::string>{"simple", "smb", "cohan", "cohan-invisible"}));
  // Slot k of the plot (k counted over the 15 slots) is centred at
  // min_x + (k + 0.5) * slot; box s of group g is in slot 5 g + s + 0.5
  // (half a slot of space before each group's first box).
  const double slot = (layout.frame.max_px.x() - layout.frame.min_px.x()) / 15.0;
  for (const auto& box : layout.boxes) {
    EXPECT_EQ(box.color_index, box.series);  // the same profile order in every group
    EXPECT_NEAR(box.center_px, layout.frame.min_px.x() + (5 * box.group + box.series + 1) * slot, 1e-9);
    EXPECT_NEAR(box.half_width_px, 0.31 * slot, 1e-9);
  }
  EXPECT_NEAR(layout.group_center_px[1], layout.frame.min_px.x() + 7.5 * slot, 1e-9);

  // A group that lists the profiles the other way round keeps their colours.
  DistributionPlot swapped;
  swapped.groups = {{"a", {{"x", {1}}, {"y", {2}}}}, {"b", {{"y", {3}}, {"x", {4}}}}};
  const DistributionLayout s = distributionLayout(swapped);
  ASSERT_EQ(s.boxes.size(), 4u);
  EXPECT_EQ(s.boxes[2].color_index, 1);
  EXPECT_EQ(s.boxes[3].color_index, 0);
}

TEST(DistributionPlotTest, EachSeriesColourStaysInItsBoxesBand) {
  const DistributionPlot plot = sweepPlot();
  const DistributionLayout layout = distributionLayout(plot);
  const Image image = distributionPlot(plot);
  const PlotFrame& f = layout.frame;
  std::vector<int> inside(layout.boxes.size(), 0);
  int strays = 0;
  for (int y = static_cast<int>(f.min_px.y()) + 2; y < static_cast<int>(f.max_px.y()) - 1; ++y) {
    for (int x = static_cast<int>(f.min_px.x()) + 2; x < static_cast<int>(f.max_px.x()) - 1; ++x) {
      const Rgba8 p = image.at(x, y);
      for (int c = 0; c < 4; ++c) {
        if (!near(p, fillOf(c), 6)) continue;
        bool in_band = false;
        for (std::size_t b = 0; b < layout.boxes.size(); ++b) {
          const auto& box = layout.boxes[b];
          if (box.color_index != c || std::abs(x + 0.5 - box.center_px) > box.half_width_px + 1.5) continue;
          in_band = true;
          ++inside[b];
        }
        if (!in_band) ++strays;
      }
    }
  }
  // Every box shows its fill (a box of 20 runs with a spread of 0.3 m is tens
  // of px tall and 2 * 0.31 * 54 = 33 px wide), and no fill colour strays.
  for (std::size_t b = 0; b < inside.size(); ++b) EXPECT_GT(inside[b], 100) << "box " << b;
  EXPECT_EQ(strays, 0);
}

TEST(DistributionPlotTest, MedianLineSitsAtTheMediansRow) {
  // One box of 1..9: q1 3, median 5, q3 7 (h = 8p: 2, 4, 6). y runs over
  // [1, 9] padded 8 % of 8 = 0.64 each side.
  DistributionPlot plot;
  plot.groups = {{"g", {{"s", {9, 1, 8, 2, 7, 3, 6, 4, 5}}}}};
  const DistributionLayout layout = distributionLayout(plot);
  EXPECT_NEAR(layout.frame.y_lo, 0.36, 1e-12);
  EXPECT_NEAR(layout.frame.y_hi, 9.64, 1e-12);
  const Image image = distributionPlot(plot);
  const auto& box = layout.boxes.at(0);
  const double median_row = layout.frame.toPixel(0.0, 5.0).y();
  const int q3_row = static_cast<int>(layout.frame.toPixel(0.0, 7.0).y());
  const int q1_row = static_cast<int>(layout.frame.toPixel(0.0, 3.0).y());
  // Dark line colour between the box's top and bottom edges: the median only.
  for (int dx : {-8, 0, 8}) {
    const int x = static_cast<int>(box.center_px) + dx;
    double sum = 0.0;
    int count = 0;
    for (int y = q3_row + 4; y < q1_row - 4; ++y) {
      if (near(image.at(x, y), lineOf(0), 40)) {
        sum += y + 0.5;
        ++count;
      }
    }
    ASSERT_GT(count, 0) << "column " << x;
    EXPECT_NEAR(sum / count, median_row, 2.0) << "column " << x;
  }
}

TEST(DistributionPlotTest, TheSameDataGiveTheSameBytes) {
  const DistributionPlot plot = sweepPlot();
  EXPECT_EQ(distributionPlot(plot).rgba, distributionPlot(plot).rgba);
  const std::string dir = testing::freshDir("distribution_same");
  writeDistributionPlot(plot, dir + "/a.png");
  writeDistributionPlot(plot, dir + "/b.png");
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  EXPECT_FALSE(bytes(dir + "/a.png").empty());
  EXPECT_EQ(bytes(dir + "/a.png"), bytes(dir + "/b.png"));
}

TEST(DistributionPlotTest, AllNanSeriesDrawsNoBoxButANote) {
  DistributionPlot plot;
  plot.groups = {{"door", {{"simple", {0.5, 0.6, 0.7, 0.8}}, {"cohan", {kNaN, kNaN, kNaN}}}}};
  const DistributionLayout layout = distributionLayout(plot);
  const Image image = distributionPlot(plot);
  const auto& empty_box = layout.boxes.at(1);
  const PlotFrame& f = layout.frame;
  int fill_pixels = 0, note_pixels = 0;
  for (int y = static_cast<int>(f.min_px.y()) + 2; y < static_cast<int>(f.max_px.y()) - 1; ++y) {
    for (int x = static_cast<int>(empty_box.center_px - empty_box.half_width_px);
         x <= static_cast<int>(empty_box.center_px + empty_box.half_width_px); ++x) {
      const Rgba8 p = image.at(x, y);
      if (near(p, fillOf(1), 6) || near(p, lineOf(1), 40)) ++fill_pixels;
      if (p.r < 160 && p.r == p.g && p.g == p.b) ++note_pixels;  // grey "n/a"
    }
  }
  EXPECT_EQ(fill_pixels, 0);
  EXPECT_GT(note_pixels, 5);
}

TEST(DistributionPlotTest, SixGroupsOfFiveKeepTheirLabelsApart) {
  DistributionPlot plot;
  plot.title = "Time to goal";
  plot.y_label = "s";
  const std::vector<std::string> names = {"door", "corridor", "office", "pillar-hall", "wall-passage", "maze-07"};
  for (std::size_t g = 0; g < names.size(); ++g) {
    DistributionGroup group{names[g], {}};
    for (int s = 0; s < 5; ++s) {
      group.series.push_back({"profile-" + std::to_string(s), runs(10 + s, 4, static_cast<int>(g) * 5 + s)});
    }
    plot.groups.push_back(group);
  }
  const DistributionLayout layout = distributionLayout(plot);
  // Neighbouring group labels, and neighbouring "n=20" notes, do not touch.
  withMeasuringCanvas(kDefaultFontPath, [&](Canvas& font) {
    for (std::size_t g = 1; g < names.size(); ++g) {
      const double gap = layout.group_center_px[g] - layout.group_center_px[g - 1];
      const double half_widths = 0.5 * (font.measure(names[g], 15).width + font.measure(names[g - 1], 15).width);
      EXPECT_GT(gap, half_widths + 4.0) << names[g];
    }
    for (std::size_t b = 1; b < layout.boxes.size(); ++b) {
      EXPECT_GT(layout.boxes[b].center_px - layout.boxes[b - 1].center_px,
                font.measure("n=20", layout.note_px).width + 4.0);
    }
  });
  // The legend stays above the data, inside the image.
  for (const Vec2& at : layout.legend_at) {
    EXPECT_LT(at.y() + 15, layout.frame.min_px.y());
    EXPECT_GE(at.x(), 0.0);
  }
  const Image image = distributionPlot(plot);
  EXPECT_EQ(image.width, layout.width);
  writePng(testing::freshDir("distribution_six") + "/six_by_five.png", image, 6);
}

TEST(DistributionPlotTest, WritesAReadablePng) {
  const std::string dir = testing::freshDir("distribution_write");
  const std::string path = dir + "/sweep/min_distance.png";  // the folder is made
  const DistributionPlot plot = sweepPlot();
  writeDistributionPlot(plot, path);
  const Image back = readPng(path);
  EXPECT_EQ(back.rgba, distributionPlot(plot).rgba);
  EXPECT_FALSE(fs::exists(path + ".part"));
}

TEST(DistributionPlotTest, AnUnwritablePathIsAnInputError) {
  const DistributionPlot plot = sweepPlot();
  EXPECT_THROW(writeDistributionPlot(plot, "/proc/lookout_plots/min_distance.png"), sim::InputError);
  EXPECT_THROW(writeDistributionPlot(plot, "/proc/min_distance.png"), sim::InputError);
}

}  // namespace
}  // namespace lookout::render
