#pragma once
// Draws one recorded step of an episode into an image: the HUD panel on top
// (hud_panel.hpp), and under it the map, walls, the robot's trail and plans,
// humans real and invisible, the map-scan contour, the passage, and a red
// marker where a collision happens. Owns its GL context; what does not
// change in an episode (the map texture, the wall triangles, and with a fit
// camera the whole background) is prepared once in the constructor.

#include <memory>
#include <string>
#include <vector>

#include "lookout/render/camera.hpp"
#include "lookout/render/gl_context.hpp"
#include "lookout/render/hud_panel.hpp"
#include "lookout/render/image.hpp"
#include "lookout/render/scene_style.hpp"
#include "lookout/scenarios/episode_observer.hpp"

namespace lookout::render {

class HudPanel;
class MapLayer;
struct LayerContext;

// The world box the fit camera shows: the map, the walls, start and goal.
WorldBox sceneBox(const scenarios::EpisodeInfo& info);

class SceneRenderer {
 public:
  // Takes the frame size (see frameLayout), camera and antialiasing from info.render.
  // Throws sim::InputError on a size that is not positive; std::runtime_error when OSMesa or the font
  // fails.
  explicit SceneRenderer(const scenarios::EpisodeInfo& info, const SceneStyle& style = SceneStyle{},
                         Antialiasing antialiasing = Antialiasing::Auto);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // trail: the robot's positions so far, oldest first. The image stays valid
  // until the next call.
  const Image& render(const scenarios::StepRecord& record, const std::vector<sim::Vec2>& trail);

  const FrameLayout& layout() const { return layout_; }
  // The camera used for this record's frame (pixels of the map part, which
  // starts layout().panel_height rows down the frame).
  Camera cameraFor(const scenarios::StepRecord& record) const;
  // The same camera in the whole frame's pixels (the map part shifted down
  // under the panel), for drawing over a rendered frame.
  Camera frameCameraFor(const scenarios::StepRecord& record) const;
  const GlContext& context() const { return *context_; }
  // True when map and walls are drawn once per episode, not per frame.
  bool cachesBackground() const { return cached_; }

 private:
  void drawBackground(const Camera& camera);
  // Draws the collision marker while one shows; returns the HUD's note ("" for none).
  std::string markCollision(const LayerContext& c, const scenarios::StepRecord& record);
  void makeWorldBackground(const WorldBox& box);
  // A following camera snapped so that the world background lands on whole
  // drawing-buffer pixels; (x, y) is where its top-left corner lands.
  Camera followCamera(const sim::Vec2& robot, int* x, int* y) const;

  scenarios::EpisodeInfo info_;  // grid pointer not used after construction
  SceneStyle style_;
  bool follow_ = false;
  bool cached_ = false;
  Camera fit_camera_;
  Camera world_camera_;  // follow camera with a cached background: the background's own
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<MapLayer> map_;
  FrameLayout layout_;
  std::unique_ptr<HudPanel> hud_;
  std::vector<std::vector<sim::Vec2>> wall_triangles_;
  sim::ContactCounts last_contacts_;
  double collision_until_ = -1.0;  // the collision marker shows until this time
  sim::Vec2 contact_ = sim::Vec2::Zero();
  bool contact_with_person_ = false;
  Image map_image_;
  Image image_;
};

}  // namespace lookout::render
