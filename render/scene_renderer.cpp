// Frame orchestration (see scene_renderer.hpp): background once, layers in
// order, read-back, then the text overlay on the CPU.

#include "render/scene_renderer.hpp"

#include <algorithm>

#include "render/map_layer.hpp"
#include "render/overlay.hpp"
#include "render/primitives.hpp"
#include "render/scene_layers.hpp"
#include "render/text.hpp"
#include "render/triangulate.hpp"
#include "sim/input_error.hpp"

namespace lookout::render {

WorldBox sceneBox(const scenarios::EpisodeInfo& info) {
  bool any = false;
  WorldBox box;
  auto include = [&](const sim::Vec2& p) {
    if (!any) {
      box.min = box.max = p;
      any = true;
    }
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  };
  if (info.grid && info.grid->width() > 0 && info.grid->height() > 0) {
    const WorldBox g = gridBox(*info.grid);
    include(g.min);
    include(g.max);
  }
  for (const auto& wall : info.walls) {
    for (const auto& p : wall.points) include(p);
  }
  include(info.start.position());
  include(info.goal.position());
  // Nothing but start and goal: show a few metres around them.
  if (box.width() < 1.0 || box.height() < 1.0) {
    box.min -= sim::Vec2(2.5, 2.5);
    box.max += sim::Vec2(2.5, 2.5);
  }
  return box;
}

SceneRenderer::SceneRenderer(const scenarios::EpisodeInfo& info, const SceneStyle& style, Antialiasing antialiasing)
    : info_(info), style_(style) {
  const auto& settings = info.render;
  if (settings.camera != "fit" && settings.camera != "follow") {
    throw sim::InputError("", 0, "render.camera", "must be \"fit\" or \"follow\", got \"" + settings.camera + "\"");
  }
  if (settings.width <= 0 || settings.height <= 0) {
    throw sim::InputError("", 0, "render.width", "image size must be positive");
  }
  follow_ = settings.camera == "follow";
  if (!follow_) fit_camera_ = Camera::fit(sceneBox(info), settings.width, settings.height, style.fit_margin_px);

  font_ = std::make_unique<Font>(style.font_path);  // before GL, so a missing font fails fast
  context_ = std::make_unique<GlContext>(
      GlContextConfig{settings.width, settings.height, settings.samples, antialiasing});
  context_->beginFrame(style_.background);  // makes the context current for the upload
  if (info.grid) map_ = std::make_unique<MapLayer>(*info.grid, style.map);
  for (const auto& wall : info.walls) wall_triangles_.push_back(triangulate(wall));
  info_.grid = nullptr;

  // A fit camera never moves: draw the background once and start every frame from it.
  if (!follow_) {
    drawBackground(fit_camera_);
    context_->saveBackground();
  }
}

SceneRenderer::~SceneRenderer() {
  if (context_) context_->makeCurrent();  // the map texture belongs to this context
  map_.reset();
}

Camera SceneRenderer::cameraFor(const scenarios::StepRecord& record) const {
  if (!follow_) return fit_camera_;
  return Camera::follow(record.robot.position(), info_.render.follow_extent, info_.render.width, info_.render.height);
}

void SceneRenderer::drawBackground(const Camera& camera) {
  context_->beginFrame(style_.background);
  if (map_) map_->draw(camera);
  const Painter painter(*context_);
  const LayerContext layers{painter, camera, style_};
  drawWalls(layers, wall_triangles_, info_.walls);
}

const Image& SceneRenderer::render(const scenarios::StepRecord& record, const std::vector<sim::Vec2>& trail) {
  const Camera camera = cameraFor(record);
  if (follow_) drawBackground(camera);
  else context_->beginFrameFromBackground();

  const Painter painter(*context_);
  const LayerContext c{painter, camera, style_};
  const auto& perceived = record.perception;
  drawPolylineWorld(c, record.global_path, 1.5, style_.global_path);
  drawPolylineWorld(c, trail, style_.trail_px, style_.trail);
  drawScanContour(c, perceived.map_scan);
  drawPassage(c, perceived.passage);
  drawPlan(c, record.plan);
  drawGoal(c, info_.goal);
  drawHumans(c, record.humans);
  drawInvisibleHumans(c, perceived.invisible_humans);
  drawCorners(c, perceived.corners);
  drawRobot(c, record.robot, info_.robot_radius);

  context_->readBack(image_);
  if (style_.overlay) drawOverlay(image_, *font_, overlayLines(record, info_.planner), style_);
  return image_;
}

}  // namespace lookout::render
