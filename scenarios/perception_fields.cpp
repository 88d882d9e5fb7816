// The robot's `sensors:` (lidar and map scan) and the top-level
// `perception:` block (tracker, invisible-human and passage detectors).

#include "scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

namespace {

void readLidar(FieldReader& parent, const std::string& key, const std::string& file,
               perception::LidarConfig& lidar) {
  if (!parent.has(key)) return;
  FieldReader f(parent.node(key), file, parent.keyPath(key));
  f.integer("rays", lidar.rays, 2, 100000);
  f.angleDegrees("fov_deg", lidar.fov, 1.0, 360.0);
  f.positive("range_max", lidar.range_max);
  f.pose("mount", lidar.mount, true);
  f.nonNegative("range_noise_stddev", lidar.range_noise_stddev);
  f.number("dropout_probability", lidar.dropout_probability, 0.0, 1.0);
  f.finish();
}

void readTracker(FieldReader& parent, const std::string& file, perception::TrackerConfig& t) {
  if (!parent.has("tracker")) return;
  FieldReader f(parent.node("tracker"), file, "perception.tracker");
  f.integer("min_beams", t.min_beams, 1, 100000);
  f.positive("forget_time", t.forget_time);
  f.nonNegative("position_noise_stddev", t.position_noise_stddev);
  f.number("velocity_smoothing", t.velocity_smoothing, 0.01, 1.0);
  f.positive("prediction_horizon", t.prediction_horizon);
  f.positive("prediction_dt", t.prediction_dt);
  f.finish();
}

void readInvisible(FieldReader& parent, const std::string& file, perception::InvisibleHumanConfig& c) {
  if (!parent.has("invisible_humans")) return;
  FieldReader f(parent.node("invisible_humans"), file, "perception.invisible_humans");
  f.angleDegrees("front_half_angle_deg", c.front_half_angle, 1.0, 180.0);
  f.positive("detection_radius", c.detection_radius);
  f.positive("gap_threshold", c.gap_threshold);
  f.boolean("code_gap_test", c.code_gap_test);
  f.positive("alpha", c.alpha);
  f.positive("human_radius", c.human_radius);
  f.nonNegative("epsilon", c.epsilon);
  f.nonNegative("walk_start", c.walk_start);
  f.finish();
}

void readPassages(FieldReader& parent, const std::string& file, perception::PassageConfig& c) {
  if (!parent.has("passages")) return;
  FieldReader f(parent.node("passages"), file, "perception.passages");
  f.nonNegative("side_tolerance", c.side_tolerance);
  f.nonNegative("min_base", c.min_base);
  f.positive("max_base", c.max_base);
  f.nonNegative("min_side", c.min_side);
  f.positive("max_side", c.max_side);
  f.boolean("code_door_test", c.code_door_test);
  f.positive("door_centre_range", c.door_centre_range);
  f.nonNegative("wall_range_tolerance", c.wall_range_tolerance);
  f.positive("wall_max_distance", c.wall_max_distance);
  f.finish();
  if (c.min_base > c.max_base) f.fail("min_base", "must not exceed max_base");
  if (c.min_side > c.max_side) f.fail("min_side", "must not exceed max_side");
}

}  // namespace

void readSensors(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "robot.sensors");
  readLidar(f, "lidar", file, scenario.robot.perception.lidar);
  readLidar(f, "map_scan", file, scenario.robot.perception.map_scan);
  f.finish();
}

void readPerception(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  FieldReader f(node, file, "perception");
  perception::PerceptionConfig& config = scenario.robot.perception;
  f.boolean("enable_invisible", config.enable_invisible);
  readTracker(f, file, config.tracker);
  readInvisible(f, file, config.invisible);
  readPassages(f, file, config.passage);
  f.finish();
}

}  // namespace lookout::scenarios
