// path.png and speed.png of a hand-made run across the door map.
//
// The run: 200 records at 10 Hz (t = 0 .. 19.9 s), the robot going straight
// along y = 4 from x = 1.0 to x = 10.5 at constant v = 0.5 m/s (w = 0),
// mode normal, then pass_through from 8 s, "normal" again from 12 s.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "render/plot_observer.hpp"
#include "render/plots.hpp"
#include "render/png_io.hpp"
#include "render_fixture.hpp"

namespace lookout::render {
namespace {

namespace fs = std::filesystem;

std::vector<scenarios::StepRecord> straightRun() {
  std::vector<scenarios::StepRecord> steps;
  for (int i = 0; i < 200; ++i) {
    scenarios::StepRecord r;
    r.index = i;
    r.time = 0.1 * i;
    r.robot = sim::Pose2{1.0 + 9.5 * i / 199.0, 4.0, 0.0};
    r.twist = sim::Twist{0.5, 0.0};
    r.mode = r.time >= 8.0 - 1e-9 && r.time < 12.0 - 1e-9 ? planner::PlannerMode::PassThrough : planner::PlannerMode::Normal;
    scenarios::HumanRecord h;
    h.position = {9.0, 7.0 - 0.02 * i};
    h.active = true;
    r.humans = {h};
    steps.push_back(r);
  }
  return steps;
}

int distinctColors(const Image& image) {
  std::set<std::uint32_t> colors;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    colors.insert(image.rgba[i] | image.rgba[i + 1] << 8 | image.rgba[i + 2] << 16);
  }
  return static_cast<int>(colors.size());
}

class PlotsTest : public ::testing::Test {
 protected:
  sim::OccupancyGrid grid = testing::doorGrid();
  scenarios::EpisodeInfo info = testing::doorInfo(grid, 800, 800);
  std::vector<scenarios::StepRecord> steps = straightRun();
  void SetUp() override { info.goal = sim::Pose2{11.0, 4.0, 0.0}; }
};

TEST_F(PlotsTest, BothFilesAreWrittenWithTheExpectedSizes) {
  const std::string dir = testing::freshDir("plots") + "/run";  // created by writePlots
  const PlotFiles files = writePlots(steps, info, dir);
  ASSERT_TRUE(fs::exists(files.path_png));
  ASSERT_TRUE(fs::exists(files.speed_png));
  EXPECT_EQ(fs::path(files.path_png).filename(), "path.png");
  EXPECT_EQ(fs::path(files.speed_png).filename(), "speed.png");
  // Path plot: the map box is the 12 x 8 m grid; 900 - 80 - 150 = 670 px for
  // 12 m = 55.83 px/m, so the data area is 670 x 446.7 px and the image
  // ceil(80 + 670 + 150) x ceil(50 + 446.7 + 70) = 900 x 567.
  const Image path = readPng(files.path_png);
  EXPECT_EQ(path.width, 900);
  EXPECT_EQ(path.height, 567);
  const Image speed = readPng(files.speed_png);
  EXPECT_EQ(speed.width, 1000);
  EXPECT_EQ(speed.height, 500);
  // Not blank: map, path, colour bar, text give many colours.
  EXPECT_GT(distinctColors(path), 100);
  EXPECT_GT(distinctColors(speed), 30);
}

TEST_F(PlotsTest, PathRunsBlueAtTheStartToRedAtTheEnd) {
  const Image image = pathPlot(steps, info);
  // Box centre (6, 4) at the data area's centre (80 + 335, 50 + 223.3);
  // x pixel = 415 + (x - 6) * 55.83. Start (1, 4) -> (135.8, 273.3): the
  // start disc, blue. End (10.5, 4) -> (666.3, 273.3): the path's last
  // stretch, red.
  const Rgba8 start = image.at(135, 273);
  EXPECT_GT(start.b, 180);
  EXPECT_LT(start.r, 80);
  const Rgba8 end = image.at(664, 273);
  EXPECT_GT(end.r, 180);
  EXPECT_LT(end.b, 80);
  // The middle wall (x = 6..6.2, y = 4.6..8): (6.1, 6) -> (420.6, 161.6), wall colour.
  EXPECT_LE(channelDistance(image.at(420, 161), toRgba8(PlotStyle{}.wall)), 3);
}

TEST_F(PlotsTest, SpeedShowsTheLinearSpeedAndTheModeChanges) {
  const Image image = speedPlot(steps, info);
  // Data area (80, 74) - (970, 430) (74 = 50 + 1.6 * 15 px for mode labels).
  // y from 0 - 0.05 to 0.5 + 0.05 (pad): v = 0.5 at 430 - 0.55 / 0.6 * 356 = 103.7.
  const Rgba8 v = image.at(300, 103);
  EXPECT_LE(channelDistance(v, toRgba8(PlotStyle{}.linear)), 40);
  // Mode change at 8 s: x = 80 + 8 / 19.9 * 890 = 437.8, dashes from the top
  // (74..79, 83..88, ...): darker than the white background there.
  EXPECT_LT(image.at(437, 76).r, 200);
  // No mode change at 4 s (x = 258.9): white there.
  EXPECT_GT(image.at(258, 76).r, 250);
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
  const PlotFiles files = observer.write(testing::freshDir("plot_observer"));
  EXPECT_EQ(readPng(files.path_png).rgba, pathPlot(steps, info).rgba);  // the same plot as from full records
}

TEST_F(PlotsTest, NoStepsIsAnError) {
  EXPECT_THROW(pathPlot({}, info), std::invalid_argument);
  EXPECT_THROW(speedPlot({}, info), std::invalid_argument);
}

}  // namespace
}  // namespace lookout::render
