#pragma once
// The frame's head-up display, in a panel above the map (never over it):
// time, speeds, mode, planner and what was perceived in two columns, a
// collision note when one happens, and a scale bar. Drawn with Cairo on a
// surface kept for the whole video, then copied into the frame's top rows.
//
// The frame's size: render.width x render.height bound the map part, and
// the panel sits on top of it. With the fit camera the map part is
// render.width wide and as tall as the scene needs at that width, up to
// render.height (then the scene fits the height and the sides stay grey): a
// 16 x 5 m scene in the 800 x 800 default is an 800 x 268 map under a 78 px
// panel, no longer two-thirds empty. With the follow camera the map part is
// render.width x render.height as given.

#include <memory>
#include <string>
#include <vector>

#include "lookout/render/camera.hpp"
#include "lookout/render/image.hpp"
#include "lookout/render/scene_style.hpp"
#include "lookout/scenarios/episode_observer.hpp"

typedef struct _cairo_surface cairo_surface_t;

namespace lookout::render {

class Canvas;

struct FrameLayout {
  int width = 0, height = 0;  // the whole frame
  int panel_height = 0;       // the HUD's rows at the top
  int map_height = 0;         // the map's rows below them (the map part is `width` wide)
  int text_px = 0;
};

FrameLayout frameLayout(const scenarios::EpisodeInfo& info, const WorldBox& scene, const SceneStyle& style);

// The scale bar's length: 1, 2 or 5 times a power of ten metres, the longest
// at most max_px long at this scale.
double scaleBarMeters(double pixels_per_meter, double max_px);

struct HudState {
  std::vector<std::string> lines;  // from overlayLines()
  double pixels_per_meter = 1.0;
  std::string collision;           // "" or what is happening ("collision: robot and person")
};

class HudPanel {
 public:
  HudPanel(const FrameLayout& layout, const SceneStyle& style);
  ~HudPanel();
  HudPanel(const HudPanel&) = delete;
  HudPanel& operator=(const HudPanel&) = delete;

  // Draws the panel into the frame's top layout.panel_height rows.
  void draw(Image& frame, const HudState& state);

 private:
  FrameLayout layout_;
  SceneStyle style_;
  cairo_surface_t* surface_ = nullptr;
  std::unique_ptr<Canvas> canvas_;
};

}  // namespace lookout::render
