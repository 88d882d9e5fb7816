// The `map:` block: a ROS map file, walls written in the scenario, or both.

#include <filesystem>

#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_field_lists.hpp"
#include "lookout/scenarios/scenario_fields.hpp"
#include "lookout/sim/world.hpp"

namespace lookout::scenarios {

namespace {

void readWall(const YAML::Node& item, const std::string& file, const std::string& key, sim::Walls& walls) {
  if (!item.IsMap() || item.size() != 1) {
    throw sim::InputError(file, lineOf(item), key,
                          "a wall is one of {segment: ...}, {box: ...}, {polygon: [[x, y], ...]}");
  }
  const std::string kind = keyName(item.begin()->first, file, key);
  const YAML::Node body = item.begin()->second;
  if (kind == "segment") {
    sim::WallSegment segment;
    FieldReader f(body, file, key + ".segment");
    f.require("from");
    f.require("to");
    f.point("from", segment.a);
    f.point("to", segment.b);
    f.positive("thickness", segment.thickness);
    f.finish();
    if ((segment.a - segment.b).norm() == 0.0) f.fail("to", "a segment needs two different end points");
    walls.segments.push_back(segment);
  } else if (kind == "box") {
    sim::WallBox box;
    FieldReader f(body, file, key + ".box");
    f.require("center");
    f.require("size");
    f.point("center", box.center);
    f.point("size", box.size);
    f.number("yaw", box.yaw, -10.0, 10.0);
    f.finish();
    if (box.size.x() <= 0.0 || box.size.y() <= 0.0) f.fail("size", "both sides of a box must be greater than 0");
    walls.boxes.push_back(box);
  } else if (kind == "polygon") {
    if (!body.IsSequence() || body.size() < 3) {
      throw sim::InputError(file, lineOf(body), key + ".polygon", "a polygon needs at least 3 points [x, y]");
    }
    sim::Polygon polygon;
    for (const auto& p : body) polygon.points.push_back(readPoint(p, file, key + ".polygon"));
    if (std::abs(sim::signedArea(polygon)) < 1e-9) {
      throw sim::InputError(file, lineOf(body), key + ".polygon", "a polygon must enclose an area");
    }
    walls.polygons.push_back(polygon);
  } else {
    throw sim::InputError(file, lineOf(item), key + "." + kind, "unknown wall kind (known: segment, box, polygon)");
  }
  // The wall just read, as the world will build it.
  sim::Walls last;
  if (kind == "segment") last.segments.push_back(walls.segments.back());
  if (kind == "box") last.boxes.push_back(walls.boxes.back());
  if (kind == "polygon") last.polygons.push_back(walls.polygons.back());
  if (!sim::wallHasShape(sim::wallPolygons(last).front())) {
    throw sim::InputError(file, lineOf(item), key + "." + kind, "the wall is smaller than 1 cm: it would have no shape");
  }
}

}  // namespace

void readMap(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "map");
  scenario.lines.map = lineOf(node);
  MapSpec& map = scenario.map;
  if (f.has("file")) {
    f.text("file", map.file);
    std::filesystem::path resolved(map.file);
    if (resolved.is_relative()) resolved = std::filesystem::path(file).parent_path() / resolved;
    if (!std::filesystem::is_regular_file(resolved)) {
      f.fail("file", "no such map file: " + resolved.string());
    }
    map.file = resolved.lexically_normal().string();
  }
  readFields(f, mapFields(), map);
  scenario.lines.map_resolution = f.has("resolution") ? lineOf(node["resolution"]) : scenario.lines.map;
  if (f.has("walls")) {
    const YAML::Node walls = f.node("walls");
    if (!walls.IsSequence()) f.fail("walls", "expected a list of walls");
    for (size_t i = 0; i < walls.size(); ++i) {
      readWall(walls[i], file, "map.walls[" + std::to_string(i) + "]", map.walls);
    }
  }
  f.finish();
  if (map.file.empty() && map.walls.empty()) {
    f.failAt(node, "", "needs a map file (file: ...) or walls (walls: [...]), or both");
  }
}

}  // namespace lookout::scenarios
