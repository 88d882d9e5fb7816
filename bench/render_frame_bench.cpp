// Rendering speed of a typical 800 x 800 frame: the door scene with a full
// 1081-ray map scan, two humans, two invisible humans and their passage, a
// 20-pose plan, a 300-point trail and the text overlay.
//   DrawAndReadBack/<mode>: draw plus read-back into an Image (target >= 200 fps),
//                           fit camera; <mode> 3 supersample (the default), 1
//                           smooth, 2 multisample
//   DrawAndReadBackFollow:  the same with the follow camera (map redrawn each frame)
//   ExportVideo:            draw, read back and pipe to ffmpeg (H.264), until
//                           the MP4 is finished (target >= 60 fps)
//   ExportFrames:           draw, read back and write PNG frames
// One core: main() sets LP_NUM_THREADS=0 (unless already set), so llvmpipe
// rasterizes in the calling thread and the CPU time column is the whole
// drawing cost on one core; the export benchmarks report wall time, ffmpeg
// encoding in its own process alongside. items_per_second is frames per
// second (from CPU time for DrawAndReadBack, wall time for the exports).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "lookout/render/frame_writer.hpp"
#include "lookout/render/scene_renderer.hpp"
#include "lookout/render/video_encoder.hpp"

namespace lookout::render {
namespace {

struct DoorScene {
  sim::OccupancyGrid grid{240, 160, 0.05, sim::Vec2(0.0, 0.0)};
  scenarios::EpisodeInfo info;
  scenarios::StepRecord record;
  std::vector<sim::Vec2> trail;

  DoorScene() {
    auto wall = [&](double x0, double y0, double x1, double y1) {
      info.walls.push_back(sim::Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}});
      for (int cy = 0; cy < grid.height(); ++cy) {
        for (int cx = 0; cx < grid.width(); ++cx) {
          const sim::Vec2 c = grid.cellCenter(cx, cy);
          if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) grid.set(cx, cy, sim::Cell::Occupied);
        }
      }
    };
    wall(0, 0, 12, 0.2);
    wall(0, 7.8, 12, 8);
    wall(0, 0, 0.2, 8);
    wall(11.8, 0, 12, 8);
    wall(6, 0, 6.2, 3.4);
    wall(6, 4.6, 6.2, 8);
    info.scenario_name = "door";
    info.planner = "cohan-invisible";
    info.grid = &grid;
    info.goal = sim::Pose2{10.0, 4.0, 0.0};
    info.render.width = info.render.height = 800;

    record.time = 12.3;
    record.robot = sim::Pose2{3.6, 3.6, 0.1};
    record.twist = sim::Twist{0.3, 0.05};
    record.mode = planner::PlannerMode::PassThrough;
    scenarios::HumanRecord a, b;
    a.position = {4.5, 6.0};
    a.active = a.visible = true;
    b.position = {8.0, 5.5};
    b.active = true;
    record.humans = {a, b};
    for (int k = 0; k <= 20; ++k) {
      record.plan.push_back(planner::TimedPose{sim::Pose2{3.6 + 0.03 * k, 3.6 + 0.002 * k * k, 0.1}, 0.1 * k});
    }
    for (double x = 3.6; x <= 10.0; x += 0.25) record.global_path.push_back({x, 4.0});
    for (int i = 0; i < 300; ++i) trail.push_back({0.5 + 3.1 * i / 299.0, 3.6 + 0.1 * std::sin(0.05 * i)});

    auto& p = record.perception;
    auto& scan = p.map_scan;
    scan.sensor_pose = record.robot;
    scan.angle_min = -0.75 * sim::kPi;
    scan.angle_increment = 1.5 * sim::kPi / 1080;
    scan.range_max = 7.0;
    for (int i = 0; i <= 1080; ++i) {
      const double angle = record.robot.yaw + scan.angle(i);
      const sim::Vec2 u(std::cos(angle), std::sin(angle));
      double r = 0.0;
      while (r < scan.range_max && !grid.blockedAt(record.robot.position() + r * u)) r += 0.01;
      scan.ranges.push_back(std::min(r, scan.range_max));
    }
    perception::CornerPair c1, c2;
    c1.v1 = {6.0, 4.6};
    c2.v1 = {6.0, 3.4};
    p.corners = {c1, c2};
    perception::InvisibleHuman h1, h2;
    h1.position = {6.5, 5.0};
    h1.yaw = std::atan2(3.6 - 5.0, 3.6 - 6.5);
    h2.position = {6.5, 3.0};
    h2.yaw = std::atan2(3.6 - 3.0, 3.6 - 6.5);
    p.invisible_humans = {h1, h2};
    p.passage.kind = perception::PassageKind::Door;
    p.passage.apex = record.robot.position();
    p.passage.base_a = h1.position;
    p.passage.base_b = h2.position;
  }
};

void DrawAndReadBack(benchmark::State& state) {
  DoorScene scene;
  const auto mode = static_cast<Antialiasing>(state.range(0));
  SceneRenderer renderer(scene.info, SceneStyle{}, mode);
  state.SetLabel(antialiasingName(renderer.context().antialiasing()));
  for (auto _ : state) {
    const Image& image = renderer.render(scene.record, scene.trail);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(DrawAndReadBack)
    ->Arg(static_cast<int>(Antialiasing::Supersample))
    ->Arg(static_cast<int>(Antialiasing::Smooth))
    ->Arg(static_cast<int>(Antialiasing::Multisample))
    ->Unit(benchmark::kMillisecond);

// The follow camera moves every frame, so the map is drawn every frame too.
void DrawAndReadBackFollow(benchmark::State& state) {
  DoorScene scene;
  scene.info.render.camera = scenarios::CameraMode::Follow;
  SceneRenderer renderer(scene.info);
  for (auto _ : state) {
    const Image& image = renderer.render(scene.record, scene.trail);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(DrawAndReadBackFollow)->Unit(benchmark::kMillisecond);

// Whole export: a 300-frame video, encoder start and finish included.
void ExportVideo(benchmark::State& state) {
  DoorScene scene;
  SceneRenderer renderer(scene.info);
  const std::string path = (std::filesystem::temp_directory_path() / "lookout_bench.mp4").string();
  const int frames = 300;
  for (auto _ : state) {
    VideoEncoder video(path, 800, 800, 10.0);
    for (int i = 0; i < frames; ++i) {
      scene.record.time = 0.1 * i;
      video.write(renderer.render(scene.record, scene.trail));
    }
    video.finish();
  }
  std::filesystem::remove(path);
  state.SetItemsProcessed(state.iterations() * frames);
}
BENCHMARK(ExportVideo)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

void ExportFrames(benchmark::State& state) {
  DoorScene scene;
  SceneRenderer renderer(scene.info);
  const std::string dir = (std::filesystem::temp_directory_path() / "lookout_bench_frames").string();
  for (auto _ : state) {
    FrameWriter frames(dir);
    for (int i = 0; i < 50; ++i) frames.write(renderer.render(scene.record, scene.trail));
  }
  std::filesystem::remove_all(dir);
  state.SetItemsProcessed(state.iterations() * 50);
}
BENCHMARK(ExportFrames)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace
}  // namespace lookout::render

int main(int argc, char** argv) {
  setenv("LP_NUM_THREADS", "0", 0);  // before any context: draw in this thread
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
