#pragma once
// Loading a ROS map_server map: a YAML file (image, resolution, origin, negate,
// occupied_thresh, free_thresh, optional mode) naming a PGM or PNG image.
// Follows map_server's "trinary" interpretation: p = (255 - value) / 255
// (or value / 255 when negate), occupied when p > occupied_thresh, free when
// p < free_thresh, unknown otherwise. Errors are InputError with file and line.
// Keys image, resolution and origin are required; negate, occupied_thresh,
// free_thresh default as below; mode is trinary (default) or scale (read the
// same way for a three-state grid); raw and a nonzero origin yaw are refused.
// PGM (P5, P2) and PNG images of any bit depth; colour is averaged to gray.

#include <string>

#include "lookout/sim/occupancy_grid.hpp"

namespace lookout::sim {

struct RosMapInfo {
  std::string image;  // path as resolved against the YAML's folder
  double resolution = 0.05;
  Vec2 origin = Vec2::Zero();
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
};

OccupancyGrid loadRosMap(const std::string& yaml_path);

// The image part alone, for tests and for maps described inline (info.image is
// ignored: image_path is read). Errors name image_path.
OccupancyGrid gridFromImage(const std::string& image_path, const RosMapInfo& info);

}  // namespace lookout::sim
