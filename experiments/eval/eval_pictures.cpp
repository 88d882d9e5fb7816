#include "lookout/experiments/eval/eval_pictures.hpp"

#include <cmath>
#include <filesystem>
#include <memory>

#include "lookout/render/png_io.hpp"
#include "lookout/render/scene_renderer.hpp"
#include "lookout/sim/ros_map.hpp"

namespace lookout::experiments {

namespace {

// A ring (or, with width <= 0, a disc) of `radius` metres at a world point.
void drawRing(render::Image& image, const render::Camera& camera, const sim::Vec2& centre, double radius,
              const render::Color& color, double width_px) {
  const sim::Vec2 c = camera.toPixel(centre);
  const double r = radius * camera.pixelsPerMeter();
  for (int y = static_cast<int>(c.y() - r - 2); y <= static_cast<int>(c.y() + r + 2); ++y) {
    for (int x = static_cast<int>(c.x() - r - 2); x <= static_cast<int>(c.x() + r + 2); ++x) {
      const double d = std::hypot(x + 0.5 - c.x(), y + 0.5 - c.y());
      const bool on = width_px > 0 ? std::abs(d - r) <= width_px / 2.0 : d <= r;
      if (on) render::blendPixel(image, x, y, color);
    }
  }
}

void drawLine(render::Image& image, const render::Camera& camera, const sim::Vec2& a, const sim::Vec2& b,
              const render::Color& color) {
  const sim::Vec2 pa = camera.toPixel(a), pb = camera.toPixel(b);
  const int steps = static_cast<int>((pb - pa).norm()) + 1;
  for (int i = 0; i <= steps; ++i) {
    const sim::Vec2 p = pa + (pb - pa) * (static_cast<double>(i) / steps);
    render::fillRect(image, static_cast<int>(p.x()) - 1, static_cast<int>(p.y()) - 1, static_cast<int>(p.x()) + 2,
                     static_cast<int>(p.y()) + 2, color);
  }
}

}  // namespace

int drawFailures(const EvalPlan& plan, const std::vector<PoseVerdict>& verdicts, const std::string& out_dir,
                 int limit, FailureKind kind) {
  const std::filesystem::path folder = std::filesystem::path(out_dir) / "failures";
  int drawn = 0;
  std::size_t row = 0;
  for (const EvalMap& map : plan.maps) {
    std::unique_ptr<sim::OccupancyGrid> grid;
    std::unique_ptr<sim::DistanceField> field;
    std::unique_ptr<perception::Perception> perception;
    std::unique_ptr<render::SceneRenderer> renderer;
    for (; row < verdicts.size() && verdicts[row].map == map.name; ++row) {
      const PoseVerdict& v = verdicts[row];
      const bool failed = kind == FailureKind::Detection ? v.failedDetection() : v.failedPassage();
      if (!failed || (limit >= 0 && drawn >= limit)) continue;
      if (!renderer) {
        grid = std::make_unique<sim::OccupancyGrid>(sim::loadRosMap(map.path));
        field = std::make_unique<sim::DistanceField>(*grid);
        perception = std::make_unique<perception::Perception>(plan.perception, *field);
        scenarios::EpisodeInfo info;
        info.scenario_name = map.name;
        info.grid = grid.get();
        // No start or goal at a single pose: put their markers far off the picture.
        info.start = info.goal = sim::Pose2{1e6, 1e6, 0.0};
        info.render.width = info.render.height = 640;
        info.render.camera = scenarios::CameraMode::Follow;
        info.render.follow_extent = 12.0;
        renderer = std::make_unique<render::SceneRenderer>(info);
        std::filesystem::create_directories(folder);
      }
      scenarios::StepRecord record;
      record.robot = v.pose;
      record.perception = perception->detect(v.pose);
      render::Image image = renderer->render(record, {v.pose.position()});
      const render::Camera camera = renderer->frameCameraFor(record);
      for (const JudgedEmergence& e : v.emergence) {
        drawRing(image, camera, e.point.position, 0.3,
                 e.found ? render::Color{0.1f, 0.7f, 0.2f, 0.9f} : render::Color{0.9f, 0.0f, 0.8f, 0.9f}, 3.0);
      }
      for (const JudgedHuman& h : v.humans) {
        if (h.verdict.label == groundtruth::HumanLabel::True) continue;
        const bool overlap = h.verdict.label == groundtruth::HumanLabel::Overlap;
        drawRing(image, camera, h.position, 0.12,
                 overlap ? render::Color{1.0f, 0.55f, 0.0f, 0.9f} : render::Color{1.0f, 0.9f, 0.0f, 0.9f}, 0.0);
      }
      if (v.passage_truth.kind != groundtruth::PassageKind::None) {
        drawLine(image, camera, v.passage_truth.a, v.passage_truth.b, {0.0f, 0.8f, 0.9f, 0.9f});
        drawRing(image, camera, v.passage_truth.a, 0.08, {0.0f, 0.8f, 0.9f, 0.9f}, 0.0);
      }
      const std::string name = std::to_string(row + 1) + "_" + v.map_set + "_truth-" +
                               groundtruth::passageKindNames().name(v.passage_truth.kind) + "_seen-" +
                               groundtruth::passageKindNames().name(v.passage_detected) + ".png";
      render::writePng((folder / name).string(), image);
      ++drawn;
    }
  }
  return drawn;
}

}  // namespace lookout::experiments
