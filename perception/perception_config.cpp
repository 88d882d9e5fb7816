// The two field lists of PerceptionConfig: the sensors' blocks come from the
// registry, each the sensor's own list; the detectors' are listed here.

#include "lookout/perception/perception_config.hpp"

#include "lookout/perception/sensors/sensor_registry.hpp"

namespace lookout::perception {

const sim::FieldListOf<PerceptionConfig>& sensorFields() {
  static const sim::FieldListOf<PerceptionConfig> list = [] {
    sim::FieldListOf<PerceptionConfig> l(
        "The robot's two scans, one lidar model: the full scan (walls and humans) feeds the tracker, the map scan "
        "(the static map only) the invisible-human detector.");
    for (const SensorEntry& sensor : sensorRegistry()) sensor.add_fields(l);
    return l;
  }();
  return list;
}

const sim::FieldListOf<PerceptionConfig>& perceptionFields() {
  using C = PerceptionConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("Perception after the scans: the visible-human tracker, the invisible-human detector "
                          "and the passage detector.");
    l.boolean("enable_invisible", &C::enable_invisible)
        .means("off: no corners, invisible humans or passages, and the map scan, their laser, is not cast (nor drawn in videos)");
    l.block("tracker", &C::tracker, trackerFields());
    l.block("invisible_humans", &C::invisible, invisibleHumanFields());
    l.block("passages", &C::passage, passageFields());
    return l;
  }();
  return list;
}

}  // namespace lookout::perception
