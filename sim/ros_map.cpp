// Loading a ROS map_server map. The YAML is read key by key so that every
// problem names its line and key; unknown keys are rejected (a typo such as
// "occupied_tresh" would otherwise silently keep the default).

#include "lookout/sim/ros_map.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "lookout/sim/field_list.hpp"
#include "lookout/sim/gray_image.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/yaml_problem.hpp"

namespace lookout::sim {

namespace {

// A map cell between 0.1 mm and 10 m (as map.resolution for walls): finer
// would need more cells than a grid holds for any room; coarser has no room
// in one cell.
constexpr double kMinResolution = 1e-4;
constexpr double kMaxResolution = 10.0;
constexpr double kMaxOrigin = 1e5;

int lineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

class MapYamlReader {
 public:
  explicit MapYamlReader(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key, const std::string& rule) const {
    throw InputError(path_, lineOf(node), key, rule);
  }

  double number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "must be a number");
    double v = 0.0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, key, "must be a number, got '" + node.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(node, key, "must be a finite number");
    return v;
  }

  bool flag(const YAML::Node& node, const std::string& key) const {
    if (node.IsScalar()) {
      const std::string& s = node.Scalar();
      if (s == "0") return false;
      if (s == "1") return true;
      try {
        return node.as<bool>();
      } catch (const YAML::Exception&) {
      }
    }
    fail(node, key, "must be 0, 1, true or false");
  }

  std::string text(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar() || node.Scalar().empty()) fail(node, key, "must be a non-empty string");
    return node.Scalar();
  }

  RosMapInfo read(std::string& mode, int& image_line) const {
    YAML::Node root;
    try {
      root = YAML::LoadFile(path_);
    } catch (const YAML::BadFile&) {
      throw InputError(path_, 0, "", "map file not found or not readable");
    } catch (const YAML::ParserException& e) {
      throw InputError(path_, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "YAML syntax error: " + yamlProblem(e));
    }
    if (!root.IsMap()) throw InputError(path_, lineOf(root), "", "a map file must be a YAML mapping");

    RosMapInfo info;
    std::set<std::string> seen;
    mode = "trinary";
    for (const auto& entry : root) {
      const YAML::Node& key_node = entry.first;
      const YAML::Node& value = entry.second;
      const std::string key = key_node.IsScalar() ? key_node.Scalar() : std::string();
      if (!seen.insert(key).second) fail(key_node, key, "key given twice");
      if (key == "image") {
        info.image = text(value, key);
        image_line = lineOf(value);
      } else if (key == "resolution") {
        info.resolution = number(value, key);
        if (info.resolution <= 0.0) fail(value, key, "must be > 0");
        if (info.resolution < kMinResolution || info.resolution > kMaxResolution) {
          fail(value, key, "must be between 0.0001 and 10 (metres per cell), got " + numberText(info.resolution));
        }
      } else if (key == "origin") {
        if (!value.IsSequence() || value.size() != 3)
          fail(value, key, "must be a list [x, y, yaw]");
        info.origin = Vec2(number(value[0], key), number(value[1], key));
        if (info.origin.cwiseAbs().maxCoeff() > kMaxOrigin) {
          fail(value, key, "x and y must be within 100 km (100000 m) of the world's origin");
        }
        if (number(value[2], key) != 0.0)
          fail(value[2], key, "a rotated map (nonzero origin yaw) is not supported");
      } else if (key == "negate") {
        info.negate = flag(value, key);
      } else if (key == "occupied_thresh") {
        info.occupied_thresh = number(value, key);
        if (info.occupied_thresh < 0.0 || info.occupied_thresh > 1.0)
          fail(value, key, "must be in [0, 1]");
      } else if (key == "free_thresh") {
        info.free_thresh = number(value, key);
        if (info.free_thresh < 0.0 || info.free_thresh > 1.0) fail(value, key, "must be in [0, 1]");
      } else if (key == "mode") {
        mode = text(value, key);
        if (mode == "raw")
          fail(value, key, "mode 'raw' is not supported (use trinary or scale)");
        if (mode != "trinary" && mode != "scale")
          fail(value, key, "must be trinary or scale, got '" + mode + "'");
      } else {
        fail(key_node, key.empty() ? "?" : key,
             "unknown key (expected image, resolution, origin, negate, occupied_thresh, "
             "free_thresh, mode)");
      }
    }
    for (const char* required : {"image", "resolution", "origin"}) {
      if (!seen.count(required)) fail(root, required, "missing required key");
    }
    if (info.free_thresh >= info.occupied_thresh) {
      throw InputError(path_, lineOf(root["free_thresh"]), "free_thresh",
                       "must be below occupied_thresh");
    }
    return info;
  }

 private:
  const std::string& path_;
};

void checkInfo(const std::string& file, const RosMapInfo& info) {
  if (!(info.resolution > 0.0) || !std::isfinite(info.resolution))
    throw InputError(file, 0, "resolution", "must be > 0");
  if (!(info.occupied_thresh >= 0.0 && info.occupied_thresh <= 1.0))
    throw InputError(file, 0, "occupied_thresh", "must be in [0, 1]");
  if (!(info.free_thresh >= 0.0 && info.free_thresh < info.occupied_thresh))
    throw InputError(file, 0, "free_thresh", "must be in [0, occupied_thresh)");
  if (!info.origin.allFinite()) throw InputError(file, 0, "origin", "must be finite");
}

}  // namespace

OccupancyGrid gridFromImage(const std::string& image_path, const RosMapInfo& info) {
  checkInfo(image_path, info);
  const GrayImage image = readGrayImage(image_path);
  OccupancyGrid grid(image.width, image.height, info.resolution, info.origin, Cell::Unknown);
  for (int row = 0; row < image.height; ++row) {
    const int cy = image.height - 1 - row;  // image row 0 is the top of the map
    for (int cx = 0; cx < image.width; ++cx) {
      const double v = image.at(cx, row);
      const double p = info.negate ? v / 255.0 : (255.0 - v) / 255.0;
      Cell cell = Cell::Unknown;
      if (p > info.occupied_thresh) {
        cell = Cell::Occupied;
      } else if (p < info.free_thresh) {
        cell = Cell::Free;
      }
      grid.set(cx, cy, cell);
    }
  }
  return grid;
}

OccupancyGrid loadRosMap(const std::string& yaml_path) {
  std::string mode;
  int image_line = 0;
  RosMapInfo info = MapYamlReader(yaml_path).read(mode, image_line);

  namespace fs = std::filesystem;
  fs::path image(info.image);
  if (image.is_relative()) image = fs::path(yaml_path).parent_path() / image;
  info.image = image.string();
  std::error_code ec;
  if (!fs::is_regular_file(image, ec)) {
    throw InputError(yaml_path, image_line, "image", "image file '" + info.image + "' not found");
  }
  try {
    return gridFromImage(info.image, info);
  } catch (const InputError& e) {
    throw InputError(yaml_path, image_line, "image", "'" + info.image + "': " + e.rule());
  }
}

}  // namespace lookout::sim
