// Frame orchestration (see scene_renderer.hpp): background once, layers in
// order, read-back under the HUD panel.

#include "lookout/render/scene_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/render/map_layer.hpp"
#include "lookout/render/hud_panel.hpp"
#include "lookout/render/overlay.hpp"
#include "lookout/render/primitives.hpp"
#include "lookout/render/scene_layers.hpp"
#include "lookout/render/triangulate.hpp"
#include "lookout/scenarios/scenario_field_lists.hpp"
#include "lookout/sim/field_checks.hpp"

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
  sim::checkFields(scenarios::renderFields(), settings, "render.");
  follow_ = settings.camera == scenarios::CameraMode::Follow;
  layout_ = frameLayout(info, sceneBox(info), style);
  if (!follow_) fit_camera_ = Camera::fit(sceneBox(info), layout_.width, layout_.map_height, style.fit_margin_px);

  hud_ = std::make_unique<HudPanel>(layout_, style);  // before GL, so a missing font fails fast
  image_ = Image(layout_.width, layout_.height, style.background);
  context_ = std::make_unique<GlContext>(
      GlContextConfig{layout_.width, layout_.map_height, settings.samples, antialiasing});
  context_->beginFrame(style_.background);  // makes the context current for the upload
  if (info.grid) map_ = std::make_unique<MapLayer>(*info.grid, style.map);
  for (const auto& wall : info.walls) wall_triangles_.push_back(triangulate(wall));
  info_.grid = nullptr;

  // A fit camera never moves: draw the background once and start every frame
  // from it. A following camera never zooms: draw the whole scene once at its
  // scale, and copy the part in view into each frame.
  if (style.cache_background && !follow_) {
    drawBackground(fit_camera_);
    context_->saveBackground();
    cached_ = true;
  } else if (style.cache_background && context_->antialiasing() != Antialiasing::Multisample) {
    makeWorldBackground(sceneBox(info));
  }
}

void SceneRenderer::makeWorldBackground(const WorldBox& box) {
  const auto& settings = info_.render;
  const double scale = std::min(layout_.width, layout_.map_height) / settings.follow_extent;
  const int k = static_cast<int>(context_->pixelScale());
  const int width = static_cast<int>(std::ceil(box.width() * scale)) + 2;
  const int height = static_cast<int>(std::ceil(box.height() * scale)) + 2;
  const double megabytes = 4.0 * width * k * height * k / (1024.0 * 1024.0);
  if (megabytes > style_.max_background_mb || std::max(width, height) * k > context_->maxBufferSize()) return;
  world_camera_ = Camera::at(box.center(), sim::Vec2(0.5 * width, 0.5 * height), scale, width, height);
  context_->beginBackground(width, height, style_.background);
  if (map_) map_->draw(world_camera_);
  const Painter painter(*context_);
  drawWalls(LayerContext{painter, world_camera_, style_}, wall_triangles_, info_.walls);
  cached_ = true;
}

Camera SceneRenderer::followCamera(const sim::Vec2& robot, int* x, int* y) const {
  const auto& settings = info_.render;
  const double w = layout_.width, h = layout_.map_height;
  const double scale = std::min(w, h) / settings.follow_extent;
  if (!cached_) return Camera::at(robot, sim::Vec2(0.5 * w, 0.5 * h), scale, layout_.width, layout_.map_height);
  // Frame pixel minus background pixel of any world point, in output px:
  //   x: w/2 - bw/2 + (bc.x - c.x) * scale,   y: h/2 - bh/2 + (c.y - bc.y) * scale;
  // rounded to whole drawing pixels, and the centre c moved to match.
  const double k = context_->pixelScale();
  const sim::Vec2 bc = world_camera_.center();
  const double half_dx = 0.5 * (w - world_camera_.width()), half_dy = 0.5 * (h - world_camera_.height());
  const double dx = std::round(k * (half_dx + (bc.x() - robot.x()) * scale));
  const double dy = std::round(k * (half_dy + (robot.y() - bc.y()) * scale));
  *x = static_cast<int>(dx);
  *y = static_cast<int>(dy);
  const sim::Vec2 center(bc.x() - (dx / k - half_dx) / scale, bc.y() + (dy / k - half_dy) / scale);
  return Camera::at(center, sim::Vec2(0.5 * w, 0.5 * h), scale, layout_.width, layout_.map_height);
}

SceneRenderer::~SceneRenderer() {
  if (context_) context_->makeCurrent();  // the map texture belongs to this context
  map_.reset();
}

Camera SceneRenderer::cameraFor(const scenarios::StepRecord& record) const {
  if (!follow_) return fit_camera_;
  int x = 0, y = 0;
  return followCamera(record.robot.position(), &x, &y);
}

Camera SceneRenderer::frameCameraFor(const scenarios::StepRecord& record) const {
  const Camera camera = cameraFor(record);
  return Camera::at(camera.center(), camera.toPixel(camera.center()) + sim::Vec2(0.0, layout_.panel_height),
                    camera.pixelsPerMeter(), layout_.width, layout_.height);
}

void SceneRenderer::drawBackground(const Camera& camera) {
  context_->beginFrame(style_.background);
  if (map_) map_->draw(camera);
  const Painter painter(*context_);
  const LayerContext layers{painter, camera, style_};
  drawWalls(layers, wall_triangles_, info_.walls);
}

const Image& SceneRenderer::render(const scenarios::StepRecord& record, const std::vector<sim::Vec2>& trail) {
  int x = 0, y = 0;
  const Camera camera = follow_ ? followCamera(record.robot.position(), &x, &y) : fit_camera_;
  if (cached_) context_->beginFrameFromBackground(x, y, style_.background);
  else drawBackground(camera);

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
  const std::string collision = markCollision(c, record);

  // The map part under the panel, then the panel.
  context_->readBack(map_image_);
  const std::size_t row_bytes = static_cast<std::size_t>(layout_.width) * 4;
  for (int y = 0; y < layout_.map_height; ++y) {
    std::copy_n(map_image_.pixel(0, y), row_bytes, image_.pixel(0, layout_.panel_height + y));
  }
  if (style_.overlay) {
    hud_->draw(image_, HudState{overlayLines(record, info_.planner), camera.pixelsPerMeter(), collision});
  }
  return image_;
}

std::string SceneRenderer::markCollision(const LayerContext& c, const scenarios::StepRecord& record) {
  // Contacts are counted since the start: a count that grew is a new collision.
  const sim::ContactCounts& now = record.contacts;
  const bool person = now.robot_human > last_contacts_.robot_human;
  const bool wall = now.robot_wall > last_contacts_.robot_wall;
  last_contacts_ = now;
  if (person || wall) {
    collision_until_ = record.time + style_.collision_marker_s;
    contact_with_person_ = person;
    contact_ = record.robot.position();
    // With a person: the contact is on the robot's rim towards the nearest one.
    double nearest = 1e300;
    for (const auto& h : record.humans) {
      const sim::Vec2 d = h.position - record.robot.position();
      if (person && d.norm() < nearest && d.norm() > 1e-9) {
        nearest = d.norm();
        contact_ = record.robot.position() + info_.robot_radius * d / d.norm();
      }
    }
  }
  if (!(record.time <= collision_until_ + 1e-9)) return "";
  drawCollision(c, record.robot.position(), info_.robot_radius, contact_, contact_with_person_);
  return contact_with_person_ ? "COLLISION: robot and person" : "COLLISION: robot and wall";
}

}  // namespace lookout::render
