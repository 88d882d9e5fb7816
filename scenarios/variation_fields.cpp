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

#include "lookout/scenarios/field_yaml.hpp"
#include "lookout/scenarios/scenario_field_lists.hpp"
#include "lookout/scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

void readVariation(const YAML::Node& node, const std::string& file, Scenario& scenario) {
  if (!node.IsDefined() || node.IsNull()) return;
  Variation& v = scenario.variation;
  v.line = lineOf(node);
  if (node.IsScalar() && node.Scalar() == "none") {
    v.enabled = false;
    return;
  }
  v.enabled = true;
  readBlock(node, file, "variation", variationFields(), v);
}

}  // namespace lookout::scenarios
