#pragma once
// Colours and sizes of everything the scene renderer draws, in one plain
// struct with defaults. Sizes are in metres (they scale with the camera)
// unless a name ends in _px.

#include <string>

#include "lookout/render/image.hpp"
#include "lookout/render/map_layer.hpp"
#include "lookout/render/canvas.hpp"

namespace lookout::render {

struct SceneStyle {
  Color background{0.90f, 0.90f, 0.92f, 1.0f};  // outside the map
  MapColors map;
  Color wall{0.22f, 0.22f, 0.26f, 1.0f};
  double fit_margin_px = 12.0;  // free border when the camera fits the map
  // Draw map and walls once per episode and copy them into each frame (a
  // following camera then moves in steps of a drawing-buffer pixel). Off:
  // redraw them every frame (slower; for comparisons).
  bool cache_background = true;
  double max_background_mb = 64.0;  // larger follow-camera backgrounds are redrawn every frame

  // Robot: footprint disc, rim and heading.
  Color robot{0.55f, 0.30f, 0.80f, 1.0f};
  Color robot_rim{0.25f, 0.10f, 0.40f, 1.0f};
  Color robot_heading{1.0f, 1.0f, 1.0f, 1.0f};
  Color goal{0.10f, 0.55f, 0.20f, 1.0f};

  // Real humans, by whether the robot sees them this step.
  Color human_visible{0.15f, 0.70f, 0.25f, 1.0f};
  Color human_hidden{0.95f, 0.55f, 0.10f, 1.0f};
  Color human_rim{0.15f, 0.15f, 0.15f, 1.0f};

  // Invisible humans, as in the paper's Fig. 1b.
  Color invisible_human{0.90f, 0.10f, 0.10f, 1.0f};
  Color invisible_arrow{0.10f, 0.25f, 0.95f, 1.0f};
  double invisible_arrow_length = 0.7;  // m

  // Map scan contour, as in the paper's Fig. 1a.
  Color scan_front{0.90f, 0.10f, 0.10f, 1.0f};
  Color scan_back{0.15f, 0.30f, 0.95f, 1.0f};
  Color scan_max_range{0.0f, 0.0f, 0.0f, 1.0f};
  Color scan_gap{0.98f, 0.82f, 0.0f, 1.0f};
  Color corner{0.98f, 0.82f, 0.0f, 1.0f};
  Color corner_rim{0.35f, 0.30f, 0.0f, 1.0f};
  double scan_gap_threshold = 0.5;  // m between consecutive end points: a gap (the paper's 0.5 m)
  double scan_line_px = 1.6;
  double corner_radius_px = 4.0;

  Color passage{0.85f, 0.15f, 0.75f, 0.9f};
  Color global_path{0.20f, 0.55f, 0.30f, 0.55f};
  Color trail{0.25f, 0.25f, 0.45f, 0.85f};
  double trail_px = 2.0;
  double plan_pose_radius_px = 3.0;

  // The HUD panel above the map (hud_panel.hpp); off: the frame is the map alone.
  bool overlay = true;
  std::string font_path = kDefaultFontPath;
  Color text{0.05f, 0.05f, 0.08f, 1.0f};
  Color panel{0.97f, 0.97f, 0.98f, 1.0f};  // opaque: it covers no map
  Color collision{0.85f, 0.05f, 0.05f, 1.0f};
  double collision_marker_s = 1.0;       // a collision stays marked this long (s)
  double text_size_fraction = 0.02;      // font size as a fraction of the frame's width
  int min_text_px = 10;
};

}  // namespace lookout::render
