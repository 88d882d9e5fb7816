// The `variation:` block: how the runs vary with the seed (variation.hpp).
//
//   variation:
//     robot:   {start_radius: 0.1, start_yaw_deg: 5}
//     humans:  {start_radius: 0.2, speed: 0.2, trigger_distance: 0.25, trigger_time: 0.5,
//               relaxation_time: 0.1, robot_strength: 0.5, field_of_view_deg: 20}
//     sensors: {lidar_range_noise_stddev: 0.01, lidar_dropout_probability: 0.01,
//               tracker_position_noise_stddev: 0.03}
//
// or `variation: none`. Without the block, nothing varies.

#include "scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

namespace {

void readOptional(FieldReader& f, const std::string& key, std::optional<double>& out, double min, double max) {
  if (!f.has(key)) return;
  double value = 0.0;
  f.number(key, value, min, max);
  out = value;
}

}  // namespace

void readVariation(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  if (!node.IsDefined() || node.IsNull()) return;
  Variation& v = scenario.variation;
  v.line = lineOf(node);
  if (node.IsScalar() && node.Scalar() == "none") {
    v.enabled = false;
    return;
  }
  FieldReader f(node, file, "variation");
  v.enabled = true;
  if (f.has("robot")) {
    FieldReader r(f.node("robot"), file, "variation.robot");
    r.number("start_radius", v.robot.start_radius, 0.0, 5.0);
    r.angleDegrees("start_yaw_deg", v.robot.start_yaw, 0.0, 180.0);
    r.finish();
  }
  if (f.has("humans")) {
    FieldReader h(f.node("humans"), file, "variation.humans");
    HumanVariation& hv = v.humans;
    h.number("start_radius", hv.start_radius, 0.0, 5.0);
    h.number("speed", hv.speed, 0.0, 2.0);
    h.number("trigger_distance", hv.trigger_distance, 0.0, 10.0);
    h.number("trigger_time", hv.trigger_time, 0.0, 600.0);
    h.number("relaxation_time", hv.relaxation_time, 0.0, 5.0);
    h.number("robot_strength", hv.robot_strength, 0.0, 50.0);
    h.angleDegrees("field_of_view_deg", hv.field_of_view, 0.0, 180.0);
    h.finish();
  }
  if (f.has("sensors")) {
    FieldReader s(f.node("sensors"), file, "variation.sensors");
    readOptional(s, "lidar_range_noise_stddev", v.sensors.lidar_range_noise_stddev, 0.0, 1.0);
    readOptional(s, "lidar_dropout_probability", v.sensors.lidar_dropout_probability, 0.0, 1.0);
    readOptional(s, "tracker_position_noise_stddev", v.sensors.tracker_position_noise_stddev, 0.0, 1.0);
    s.finish();
  }
  f.finish();
}

}  // namespace lookout::scenarios
