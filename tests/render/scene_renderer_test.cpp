// Pixels of tiny rendered scenes, at positions worked out by hand.
//
// The scene: a 10 x 10 m free grid (0.5 m cells, origin (0, 0)) in a
// 100 x 100 px image, fit camera with a 10 px margin: 80 px for 10 m, so
// 8 px/m, and the map centre (5, 5) at the image centre (50, 50):
//   pixel x = 50 + (x - 5) * 8,   pixel y = 50 - (y - 5) * 8.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "lookout/render/hud_panel.hpp"
#include "lookout/render/scene_renderer.hpp"
#include "render_fixture.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::render {
namespace {

using sim::Vec2;

constexpr int kTolerance = 3;  // per channel, for rounding in blending and averaging

struct TinyScene {
  sim::OccupancyGrid grid{20, 20, 0.5, sim::Vec2(0.0, 0.0)};
  scenarios::EpisodeInfo info;
  SceneStyle style;
  scenarios::StepRecord record;

  TinyScene() {
    info.grid = &grid;
    info.robot_radius = 1.0;  // 8 px, big enough to sample inside
    info.goal = sim::Pose2{8.0, 2.0, 0.0};  // marker at (74, 74), away from what is checked
    info.render.width = 100;
    info.render.height = 100;
    info.render.samples = 4;
    style.fit_margin_px = 10.0;
    style.overlay = false;
    record.robot = sim::Pose2{2.5, 2.5, 0.0};  // -> pixel (30, 70)
  }
};

void expectColor(const Image& image, int x, int y, const Color& expected, const char* what) {
  const Rgba8 got = image.at(x, y);
  EXPECT_LE(channelDistance(got, toRgba8(expected)), kTolerance)
      << what << " at (" << x << ", " << y << "): got " << int(got.r) << "," << int(got.g) << "," << int(got.b);
}

TEST(SceneRendererTest, RobotAtItsProjectedCentreAndBackgroundElsewhere) {
  TinyScene scene;
  SceneRenderer renderer(scene.info, scene.style);
  const Image& image = renderer.render(scene.record, {});
  ASSERT_EQ(image.width, 100);
  ASSERT_EQ(image.height, 100);
  // Robot (2.5, 2.5): x = 50 + (2.5 - 5) * 8 = 30, y = 50 - (2.5 - 5) * 8 = 70.
  // Its heading starts 0.35 r = 2.8 px to the right, so (30, 70) and
  // (28, 71) are pure footprint.
  expectColor(image, 30, 70, scene.style.robot, "robot centre");
  expectColor(image, 28, 71, scene.style.robot, "robot body");
  // Free map at (8.75, 6.25): pixel (50 + 30, 50 - 10) = (80, 40).
  expectColor(image, 80, 40, scene.style.map.free, "free cell");
  // Outside the map: the 10 px margin, e.g. (3, 50) and (50, 96).
  expectColor(image, 3, 50, scene.style.background, "margin");
  expectColor(image, 50, 96, scene.style.background, "margin");
}

TEST(SceneRendererTest, OccupiedCellShowsWhereItProjects) {
  TinyScene scene;
  // Cell (15, 15) covers x, y in [7.5, 8.0]; its centre (7.75, 7.75) projects
  // to (50 + 2.75 * 8, 50 - 2.75 * 8) = (72, 28); the cell spans px 70..74.
  scene.grid.set(15, 15, sim::Cell::Occupied);
  scene.grid.set(2, 17, sim::Cell::Unknown);  // centre (1.25, 8.75) -> (20, 20)
  SceneRenderer renderer(scene.info, scene.style);
  const Image& image = renderer.render(scene.record, {});
  expectColor(image, 72, 28, scene.style.map.occupied, "occupied cell");
  expectColor(image, 20, 20, scene.style.map.unknown, "unknown cell");
  // The free neighbour cell (16, 15), centre (8.25, 7.75) -> (76, 28).
  expectColor(image, 76, 28, scene.style.map.free, "free neighbour");
}

TEST(SceneRendererTest, HumansAreColouredByVisibility) {
  TinyScene scene;
  scenarios::HumanRecord seen, hidden;
  seen.position = {5.0, 7.5};    // -> (50, 30)
  seen.radius = 1.0;
  seen.active = seen.visible = true;
  seen.yaw = -sim::kPi / 2;      // its heading tick points down, away from the centre
  hidden.position = {7.5, 5.0};  // -> (70, 50)
  hidden.radius = 1.0;
  hidden.active = true;
  hidden.yaw = -sim::kPi / 2;
  scene.record.humans = {seen, hidden};
  SceneRenderer renderer(scene.info, scene.style);
  const Image& image = renderer.render(scene.record, {});
  expectColor(image, 50, 30, scene.style.human_visible, "visible human");
  expectColor(image, 70, 50, scene.style.human_hidden, "hidden human");
}

TEST(SceneRendererTest, InvisibleHumanIsARedRingWithABlueArrowToTheRobot) {
  TinyScene scene;
  perception::InvisibleHuman h;
  h.position = {5.0, 5.0};  // -> (50, 50)
  h.radius = 1.0;           // ring of 8 px radius, 2 px wide
  h.yaw = 0.0;              // arrow to the right: 0.7 m = 5.6 px, to (55.6, 50)
  scene.record.perception.invisible_humans = {h};
  SceneRenderer renderer(scene.info, scene.style);
  const Image& image = renderer.render(scene.record, {});
  // The ring's left side at x = 50 - 8 = 42 covers px 41 and 42 on row y = 50.
  expectColor(image, 41, 50, scene.style.invisible_human, "ring");
  // The top of the ring, (50, 42) -> px row 41.
  expectColor(image, 50, 41, scene.style.invisible_human, "ring top");
  // Inside the ring, away from the arrow: the map shows through.
  expectColor(image, 46, 53, scene.style.map.free, "inside the ring");
  // The arrow's head (tip at 55.6, head 6 px long) covers (53, 50).
  expectColor(image, 53, 50, scene.style.invisible_arrow, "arrow head");
}

// A scan from (5, 5) with three rays; returns the colour at the midpoint of
// the segment between the first two end points.
Rgba8 scanColorAt(double angle_min, double increment, std::vector<double> ranges, double range_max,
                  Vec2 expect_mid_world) {
  TinyScene scene;
  scene.style.scan_line_px = 4.0;  // wide, so that the midpoint pixel is fully covered
  scene.record.robot = sim::Pose2{5.0, 5.0, 0.0};
  scene.info.robot_radius = 0.2;
  perception::Scan& scan = scene.record.perception.map_scan;
  scan.sensor_pose = scene.record.robot;
  scan.angle_min = angle_min;
  scan.angle_increment = increment;
  scan.range_max = range_max;
  scan.ranges = std::move(ranges);
  SceneRenderer renderer(scene.info, scene.style);
  const Image& image = renderer.render(scene.record, {});
  const Vec2 px(50 + (expect_mid_world.x() - 5) * 8, 50 - (expect_mid_world.y() - 5) * 8);
  return image.at(static_cast<int>(px.x()), static_cast<int>(px.y()));
}

TEST(SceneRendererTest, MapScanIsColouredAsInFigure1a) {
  SceneStyle style;
  // Front: rays at -0.05 and +0.05 rad, 3 m: end points (7.996, 4.850) and
  // (7.996, 5.150), 0.3 m apart (< 0.5: no gap); midpoint (7.996, 5) ->
  // pixel (74, 50). Red.
  EXPECT_LE(channelDistance(scanColorAt(-0.05, 0.1, {3, 3, 3}, 7.0, {7.996, 5.0}), toRgba8(style.scan_front)),
            kTolerance);
  // Behind: the same rays turned by pi, midpoint (2.004, 5) -> pixel (26, 50). Blue.
  EXPECT_LE(channelDistance(scanColorAt(sim::kPi - 0.05, 0.1, {3, 3, 3}, 7.0, {2.004, 5.0}),
                            toRgba8(style.scan_back)),
            kTolerance);
  // At full range (range_max = 3): black.
  EXPECT_LE(channelDistance(scanColorAt(-0.05, 0.1, {3, 3, 3}, 3.0, {7.996, 5.0}), toRgba8(style.scan_max_range)),
            kTolerance);
  // A gap: ranges 1 and 3 along nearly the same direction, end points 2 m
  // apart; midpoint about (7.0, 5.05) -> pixel (66, 49). Yellow.
  const double a0 = -0.05, a1 = 0.05;
  const Vec2 mid = 0.5 * (Vec2(5 + std::cos(a0), 5 + std::sin(a0)) + Vec2(5 + 3 * std::cos(a1), 5 + 3 * std::sin(a1)));
  EXPECT_LE(channelDistance(scanColorAt(a0, 0.1, {1, 3, 3}, 7.0, mid), toRgba8(style.scan_gap)), kTolerance);
}

TEST(SceneRendererTest, RendersWithoutADisplay) {
  // OSMesa needs no X server: take DISPLAY away and still get the robot.
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  TinyScene scene;
  SceneRenderer renderer(scene.info, scene.style);
  const Image& image = renderer.render(scene.record, {});
  expectColor(image, 30, 70, scene.style.robot, "robot centre without DISPLAY");
}

TEST(SceneRendererTest, EveryAntialiasingModeDrawsTheSameScene) {
  for (Antialiasing mode : {Antialiasing::Smooth, Antialiasing::Multisample, Antialiasing::Supersample}) {
    TinyScene scene;
    SceneRenderer renderer(scene.info, scene.style, mode);
    EXPECT_EQ(renderer.context().antialiasing(), mode);
    const Image& image = renderer.render(scene.record, {});
    expectColor(image, 30, 70, scene.style.robot, antialiasingName(mode));
    expectColor(image, 80, 40, scene.style.map.free, antialiasingName(mode));
  }
}

TEST(SceneRendererTest, FollowCameraKeepsTheRobotAtTheCentre) {
  TinyScene scene;
  scene.info.render.camera = scenarios::CameraMode::Follow;
  scene.info.render.follow_extent = 5.0;  // 100 px / 5 m = 20 px/m
  SceneRenderer renderer(scene.info, scene.style);
  for (double x : {2.5, 6.0}) {
    scene.record.robot = sim::Pose2{x, 5.0, sim::kPi};  // heading left, off the centre
    const Image& image = renderer.render(scene.record, {});
    expectColor(image, 50, 50, scene.style.robot, "followed robot");
    // 1.5 m right of the robot is 30 px right: the robot's rim is at 20 px.
    expectColor(image, 80, 50, scene.style.map.free, "beside the robot");
  }
}

TEST(SceneRendererTest, CachedFollowBackgroundEqualsRedrawingIt) {
  // The follow camera copies the part in view of a background drawn once;
  // an off-by-one in where it is copied would shift the walls by a pixel
  // (a 200-level difference on their edges). Compare with redrawing the map
  // under the same (snapped) camera, at three robot positions, one near the
  // map's edge so that part of the frame lies outside the background.
  const sim::OccupancyGrid grid = testing::doorGrid();
  scenarios::EpisodeInfo info = testing::doorInfo(grid, 160, 120);
  info.render.camera = scenarios::CameraMode::Follow;
  info.render.follow_extent = 4.0;  // 120 px / 4 m = 30 px/m
  SceneStyle cached_style, redrawn_style;
  cached_style.overlay = redrawn_style.overlay = false;
  redrawn_style.cache_background = false;
  SceneRenderer cached(info, cached_style);
  SceneRenderer redrawn(info, redrawn_style);
  ASSERT_TRUE(cached.cachesBackground());
  ASSERT_FALSE(redrawn.cachesBackground());
  for (const sim::Vec2& at : {sim::Vec2(5.83, 3.91), sim::Vec2(6.1, 4.02), sim::Vec2(0.7, 7.6)}) {
    scenarios::StepRecord record;
    record.robot = sim::Pose2{at.x(), at.y(), 0.3};
    // The redrawn renderer follows the robot exactly; put its robot where the
    // cached one's snapped camera centre is, so both cameras agree.
    const Camera camera = cached.cameraFor(record);
    EXPECT_LT((camera.center() - at).norm(), 0.5 / 30.0 + 1e-9);  // snapped by at most half a drawing pixel
    const Image a = cached.render(record, {});
    scenarios::StepRecord shifted = record;
    shifted.robot.x = camera.center().x();
    shifted.robot.y = camera.center().y();
    const Image& b = redrawn.render(shifted, {});
    int worst = 0;
    for (int y = 0; y < a.height; ++y) {
      for (int x = 0; x < a.width; ++x) {
        // Ignore the robot itself, drawn at slightly different places.
        if ((Vec2(x + 0.5, y + 0.5) - Vec2(80, 60)).norm() < 16.0) continue;
        worst = std::max(worst, channelDistance(a.at(x, y), b.at(x, y)));
      }
    }
    EXPECT_LE(worst, 2) << "robot at " << at.transpose();
  }
}

TEST(SceneRendererTest, TheHudIsAPanelAboveTheMapNotOverIt) {
  TinyScene scene;
  scene.info.render.width = scene.info.render.height = 300;
  SceneRenderer plain(scene.info, scene.style);
  const Image without = plain.render(scene.record, {});
  scene.style.overlay = true;
  SceneRenderer hud(scene.info, scene.style);
  const Image& with = hud.render(scene.record, {});
  // Text size: 300 * 0.02 = 6, raised to the 10 px minimum; the panel is
  // 3 rows * 1.3 * 10 + 0.9 * 10 = 48 px tall, on top of the unchanged map.
  const int panel = hud.layout().panel_height;
  ASSERT_EQ(panel, 48);
  ASSERT_EQ(with.width, 300);
  ASSERT_EQ(with.height, without.height + panel);
  int map_changed = 0, panel_ink = 0;
  for (int y = 0; y < without.height; ++y) {
    for (int x = 0; x < 300; ++x) map_changed += channelDistance(without.at(x, y), with.at(x, y + panel)) > 0;
  }
  for (int y = 0; y < panel; ++y) {
    for (int x = 0; x < 300; ++x) panel_ink += with.at(x, y).r < 100;
  }
  EXPECT_EQ(map_changed, 0);  // nothing of the map is covered
  EXPECT_GT(panel_ink, 200);  // several lines of glyphs, and the scale bar
}

TEST(SceneRendererTest, TheFrameFollowsAWideMapsAspect) {
  // A 16 x 5 m room (walls only) in the 800 x 800 default: fit at
  // (800 - 2 * 12) / 16 = 48.5 px/m (the height allows 776 / 5 = 155), so the
  // map part is 5 * 48.5 + 24 = 266.5 -> 268 px (even, for video). The panel
  // at 800 px: text 800 * 0.02 = 16 px, 3 * 1.3 * 16 + 0.9 * 16 = 76.8 -> 78.
  scenarios::EpisodeInfo info;
  info.walls = {sim::Polygon{{{0, 0}, {16, 0}, {16, 5}, {0, 5}}}};
  info.start = sim::Pose2{1.0, 2.5, 0.0};
  info.goal = sim::Pose2{15.0, 2.5, 0.0};
  const FrameLayout layout = frameLayout(info, sceneBox(info), SceneStyle{});
  EXPECT_EQ(layout.width, 800);
  EXPECT_EQ(layout.map_height, 268);
  EXPECT_EQ(layout.panel_height, 78);
  EXPECT_EQ(layout.height, 346);
  // The size option still bounds it: 400 x 100 fits the height instead,
  // (100 - 24) / 5 = 15.2 px/m, the map part 100 px.
  info.render.width = 400;
  info.render.height = 100;
  EXPECT_EQ(frameLayout(info, sceneBox(info), SceneStyle{}).map_height, 100);
  // A following camera keeps the size given.
  info.render.camera = scenarios::CameraMode::Follow;
  EXPECT_EQ(frameLayout(info, sceneBox(info), SceneStyle{}).map_height, 100);
}

TEST(SceneRendererTest, TheScaleBarIsARoundNumberOfMetres) {
  // 48.5 px/m, at most 144 px: 144 / 48.5 = 2.97 m -> 2 m.
  EXPECT_DOUBLE_EQ(scaleBarMeters(48.5, 144.0), 2.0);
  // 10 px/m, at most 120 px: 12 m -> 10 m; 300 px/m, 100 px: 0.33 m -> 0.2 m.
  EXPECT_DOUBLE_EQ(scaleBarMeters(10.0, 120.0), 10.0);
  EXPECT_DOUBLE_EQ(scaleBarMeters(300.0, 100.0), 0.2);
}

TEST(SceneRendererTest, ACollisionIsMarkedInRedWhenItHappens) {
  TinyScene scene;
  SceneRenderer renderer(scene.info, scene.style);
  scenarios::HumanRecord person;
  person.position = {4.0, 2.5};  // 1.5 m right of the robot: the contact on the rim at (3.5, 2.5)
  person.radius = 0.5;
  scene.record.humans = {person};
  scene.record.time = 1.0;
  const Image before = renderer.render(scene.record, {});
  // Contact point (3.5, 2.5) -> pixel (50 + (3.5 - 5) * 8, 70) = (38, 70).
  const Rgba8 red = toRgba8(scene.style.collision);
  EXPECT_GT(channelDistance(before.at(38, 70), red), 60);
  scene.record.time = 1.1;
  scene.record.contacts.robot_human = 1;  // the count grew: a collision now
  const Image& now = renderer.render(scene.record, {});
  EXPECT_LE(channelDistance(now.at(38, 70), red), 20);
  // Still marked 0.9 s later, gone after collision_marker_s (1 s).
  scene.record.time = 2.0;
  EXPECT_LE(channelDistance(renderer.render(scene.record, {}).at(38, 70), red), 20);
  scene.record.time = 2.2;
  EXPECT_GT(channelDistance(renderer.render(scene.record, {}).at(38, 70), red), 60);
}

TEST(SceneRendererTest, CameraModesHaveTheirScenarioNames) {
  // The one name table the scenario key render.camera reads.
  EXPECT_STREQ(scenarios::cameraModeName(scenarios::CameraMode::Fit), "fit");
  EXPECT_STREQ(scenarios::cameraModeName(scenarios::CameraMode::Follow), "follow");
}

}  // namespace
}  // namespace lookout::render
