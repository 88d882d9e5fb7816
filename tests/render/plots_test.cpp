// path, distance and speed figures of a hand-made run across the door map.
//
// The run: 200 records at 10 Hz (t = 0 .. 19.9 s), the robot going straight
// along y = 4 from x = 1.0 to x = 10.5 (x_i = 1 + 9.5 i / 199) at v = 0.5 m/s,
// mode normal, pass_through from 8 s, normal again from 12 s,
// approaching_goal from 18 s. One person walks down x = 9 from y = 7
// (y_i = 7 - 0.02 i).
//
// Closest approach, by hand: d_i^2 = (8 - 9.5 i / 199)^2 + (3 - 0.02 i)^2 is
// least where its derivative vanishes, i = (8 * 9.5 / 199 + 0.06) /
// ((9.5 / 199)^2 + 0.02^2) = 0.44191 / 0.0026790 = 164.95, so record 165
// (t = 16.5 s): robot (8.877, 4), person (9, 3.7), d = hypot(0.123, 0.3) =
// 0.3243 m (records 164 and 166 give 0.3280 and 0.3288).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "lookout/render/plot_observer.hpp"
#include "lookout/render/plots.hpp"
#include "lookout/render/png_io.hpp"
#include "render_fixture.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::render {
namespace {

namespace fs = std::filesystem;

planner::PlannerMode modeAt(double t) {
  if (t >= 18.0 - 1e-9) return planner::PlannerMode::ApproachingGoal;
  if (t >= 8.0 - 1e-9 && t < 12.0 - 1e-9) return planner::PlannerMode::PassThrough;
  return planner::PlannerMode::Normal;
}

std::vector<scenarios::StepRecord> straightRun() {
  std::vector<scenarios::StepRecord> steps;
  for (int i = 0; i < 200; ++i) {
    scenarios::StepRecord r;
    r.index = i;
    r.time = 0.1 * i;
    r.robot = sim::Pose2{1.0 + 9.5 * i / 199.0, 4.0, 0.0};
    r.twist = sim::Twist{0.5, 0.0};
    r.mode = modeAt(r.time);
    scenarios::HumanRecord h;
    h.position = {9.0, 7.0 - 0.02 * i};
    h.radius = 0.3;
    h.active = true;
    r.humans = {h};
    steps.push_back(r);
  }
  return steps;
}

std::string text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos; at = haystack.find(needle, at + 1)) ++n;
  return n;
}

bool near(const Rgba8& pixel, const Color& c, int tolerance) { return channelDistance(pixel, toRgba8(c)) <= tolerance; }

class PlotsTest : public ::testing::Test {
 protected:
  sim::OccupancyGrid grid = testing::doorGrid();
  scenarios::EpisodeInfo info = testing::doorInfo(grid, 800, 800);
  std::vector<scenarios::StepRecord> steps = straightRun();
  PlotStyle style;
  void SetUp() override {
    info.goal = sim::Pose2{11.0, 4.0, 0.0};
    info.human_names = {"crossing"};
  }
  PathLayout path() {
    PathLayout layout;
    withMeasuringCanvas(style.font_path, [&](Canvas& c) { layout = pathLayout(c, steps, info, style); });
    return layout;
  }
};

TEST_F(PlotsTest, TheClosestApproachIsRecord165) {
  const ClosestApproach c = closestApproach(steps, info.robot_radius);
  EXPECT_EQ(c.step, 165);
  EXPECT_EQ(c.person, 0);
  EXPECT_NEAR(c.distance, 0.3243, 1e-4);
  EXPECT_NEAR(c.clearance, 0.3243 - info.robot_radius - 0.3, 1e-4);
  EXPECT_DOUBLE_EQ(c.time, 16.5);
  EXPECT_EQ(closestApproach({}, 0.3).person, -1);
}

TEST_F(PlotsTest, ThreeFiguresInEachFormatAsked) {
  const std::string dir = testing::freshDir("plots") + "/run";  // created by writePlots
  const auto files = writePlots(steps, info, dir, {FigureFormat::Png, FigureFormat::Svg, FigureFormat::Pdf});
  ASSERT_EQ(files.size(), 9u);
  for (const char* name : {"path", "distance", "speed"}) {
    for (const char* ext : {".png", ".svg", ".pdf"}) EXPECT_TRUE(fs::exists(dir + "/" + name + ext)) << name << ext;
  }
  // The PNG is what the layout says: 900 wide for the path figure, 1000 x 520 for the others.
  const PathLayout layout = path();
  const Image png = readPng(dir + "/path.png");
  EXPECT_EQ(png.width, 900);
  EXPECT_EQ(png.height, static_cast<int>(layout.height));
  EXPECT_EQ(readPng(dir + "/distance.png").width, 1000);
  EXPECT_EQ(readPng(dir + "/speed.png").height, 520);
  // The PDF is a PDF; the SVG is a whole SVG document whose drawing has the
  // person's one track as 199 segments coloured by time, each a <path>
  // (plus glyph outlines, walls and axes, which are paths too: at least that).
  EXPECT_EQ(text(dir + "/path.pdf").rfind("%PDF-", 0), 0u);
  const std::string svg = text(dir + "/path.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_GT(count(svg, "<path"), 2 * 199);
  EXPECT_FALSE(fs::exists(dir + "/path.svg.part"));
}

TEST_F(PlotsTest, PathAspectFollowsTheMap) {
  // The door grid is 12 x 8 m; the data area is 900 - 72 - 120 = 708 wide,
  // so 708 * 8 / 12 = 472 tall.
  const PathLayout layout = path();
  const PlotFrame& f = layout.area.frame;
  EXPECT_NEAR(f.max_px.x() - f.min_px.x(), 708.0, 1e-6);
  EXPECT_NEAR(f.max_px.y() - f.min_px.y(), 472.0, 1e-6);
}

TEST_F(PlotsTest, PathMarksTheClosestApproachOnBothTracks) {
  const PathLayout layout = path();
  const Camera& camera = layout.area.camera;
  // Record 165's positions (see the top), through the figure's camera.
  EXPECT_LT((layout.closest_robot_px - camera.toPixel({1.0 + 9.5 * 165 / 199.0, 4.0})).norm(), 1e-9);
  EXPECT_LT((layout.closest_person_px - camera.toPixel({9.0, 3.7})).norm(), 1e-9);
  const Image image = runFigureImage(RunFigure::Path, steps, info, style);
  for (const Vec2& p : {layout.closest_robot_px, layout.closest_person_px}) {
    EXPECT_TRUE(near(image.at(static_cast<int>(p.x()), static_cast<int>(p.y())), style.closest, 12))
        << p.transpose();
  }
  // Six legend entries with people; labels inside the map, overlapping none.
  ASSERT_EQ(layout.legend.size(), 6u);
  EXPECT_EQ(layout.legend.back().label, "closest approach");
  ASSERT_EQ(layout.names.size(), 1u);
  ASSERT_EQ(layout.labels.size(), 2u);  // the name and the closest approach's note
  EXPECT_FALSE(layout.labels[0].overlaps(layout.labels[1]));
  for (const Box& b : layout.labels) {
    EXPECT_GE(b.min.x(), layout.area.frame.min_px.x());
    EXPECT_LE(b.max.x(), layout.area.frame.max_px.x());
  }
  for (const auto& e : layout.legend) EXPECT_TRUE(e.text.inside(layout.width, layout.height)) << e.label;
}

TEST_F(PlotsTest, PathWithoutPeopleHasThreeLegendEntries) {
  for (auto& s : steps) s.humans.clear();
  EXPECT_EQ(path().legend.size(), 3u);  // robot path, robot start, goal
}

TEST_F(PlotsTest, DistanceMarksTheClosestApproachOverTheZones) {
  DistanceLayout layout;
  withMeasuringCanvas(style.font_path, [&](Canvas& c) { layout = distanceLayout(c, steps, info, style); });
  const Image image = runFigureImage(RunFigure::Distance, steps, info, style);
  EXPECT_LT((layout.closest_px - layout.frame.toPixel(16.5, 0.3243)).norm(), 0.05);
  EXPECT_TRUE(near(image.at(static_cast<int>(layout.closest_px.x()), static_cast<int>(layout.closest_px.y())),
                   style.closest, 12));
  // Away from the curves (t = 2 s, where the person is 7.6 m away), the
  // intimate zone's shade at 0.3 m and the social zone's at 3 m. (The
  // clearance dips below 0, so the y axis starts below 0.)
  const Vec2 intimate = layout.frame.toPixel(2.0, 0.3), social = layout.frame.toPixel(2.0, 3.0);
  EXPECT_TRUE(near(image.at(static_cast<int>(intimate.x()), static_cast<int>(intimate.y())), style.intimate, 3));
  EXPECT_TRUE(near(image.at(static_cast<int>(social.x()), static_cast<int>(social.y())), style.social, 3));
  // Legend: the person, the two line styles, the marker.
  ASSERT_EQ(layout.legend.size(), 4u);
  EXPECT_EQ(layout.legend[0].label, "crossing");
}

TEST_F(PlotsTest, SpeedNamesEveryModeInTheLegendWithoutOverlapOrClipping) {
  SpeedLayout layout;
  withMeasuringCanvas(style.font_path, [&](Canvas& c) { layout = speedLayout(c, steps, info, style); });
  ASSERT_EQ(layout.legend.size(), 5u);  // v, omega, and the three modes
  EXPECT_EQ(layout.legend[4].label, "mode approaching_goal");
  for (std::size_t i = 0; i < layout.legend.size(); ++i) {
    EXPECT_TRUE(layout.legend[i].text.inside(layout.width, layout.height)) << layout.legend[i].label;
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(layout.legend[i].text.overlaps(layout.legend[j].text));
  }
  // The mode strip at t = 10 s (pass_through) and t = 4 s (normal) differ.
  const Image image = runFigureImage(RunFigure::Speed, steps, info, style);
  const double y = 0.5 * (layout.mode_strip.min.y() + layout.mode_strip.max.y());
  const Rgba8 pass = image.at(static_cast<int>(layout.frame.toPixel(10.0, 0).x()), static_cast<int>(y));
  const Rgba8 normal = image.at(static_cast<int>(layout.frame.toPixel(4.0, 0).x()), static_cast<int>(y));
  EXPECT_GT(channelDistance(pass, normal), 60);
  // v = 0.5 at t = 5 s is on the linear speed's line.
  const Vec2 v = layout.frame.toPixel(5.0, 0.5);
  EXPECT_TRUE(near(image.at(static_cast<int>(v.x()), static_cast<int>(v.y())), style.linear, 40));
}

TEST_F(PlotsTest, PlotObserverKeepsWhatPlotsNeedAndWritesThem) {
  PlotObserver observer;
  observer.begin(info);
  EXPECT_THROW(observer.write(testing::freshDir("plot_observer_empty")), std::logic_error);
  for (auto record : steps) {
    record.perception.map_scan.ranges.assign(1081, 3.0);  // heavy parts the plots do not need
    record.plan.resize(20);
    observer.step(record);
  }
  ASSERT_EQ(observer.steps().size(), 200u);
  const auto& kept = observer.steps()[80];  // t = 8 s: x = 1 + 9.5 * 80 / 199 = 4.819
  EXPECT_DOUBLE_EQ(kept.time, 8.0);
  EXPECT_NEAR(kept.robot.x, 4.819, 1e-3);
  EXPECT_EQ(kept.mode, planner::PlannerMode::PassThrough);
  EXPECT_EQ(kept.humans.size(), 1u);
  EXPECT_TRUE(kept.perception.map_scan.ranges.empty());
  EXPECT_TRUE(kept.plan.empty());
  const auto files = observer.write(testing::freshDir("plot_observer"));
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(readPng(files[0]).rgba, runFigureImage(RunFigure::Path, steps, info).rgba);  // as from full records
}

TEST_F(PlotsTest, NoStepsIsAnError) {
  EXPECT_THROW(runFigureImage(RunFigure::Path, {}, info), std::invalid_argument);
  EXPECT_THROW(runFigureImage(RunFigure::Speed, {}, info), std::invalid_argument);
  EXPECT_THROW(writePlots({}, info, testing::freshDir("plots_none")), std::invalid_argument);
}

TEST(FigureFileTest, TheExtensionNamesTheFormat) {
  EXPECT_EQ(figureFormatOf("a/b.PDF", "--out"), FigureFormat::Pdf);
  EXPECT_EQ(figureFormatOf("x.svg", "--out"), FigureFormat::Svg);
  EXPECT_THROW(figureFormatOf("x.jpg", "--out"), sim::InputError);
  EXPECT_EQ(parseFigureFormats("png,PDF,png", "--plot-formats"),
            (std::vector<FigureFormat>{FigureFormat::Png, FigureFormat::Pdf}));
  EXPECT_THROW(parseFigureFormats("png,tiff", "--plot-formats"), sim::InputError);
  EXPECT_THROW(parseFigureFormats("", "--plot-formats"), sim::InputError);
}

}  // namespace
}  // namespace lookout::render
