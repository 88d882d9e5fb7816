// The sensor table and the sensors made from it.

#include "lookout/perception/sensors/sensor_registry.hpp"

#include "lookout/perception/sensors/full_scan.hpp"
#include "lookout/perception/sensors/map_scan.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::perception {

namespace {

// A line of the table: the sensor's config block at `member` of
// PerceptionConfig, its field list, and its class, built from that block.
template <class S, class Config>
SensorEntry sensor(const char* name, Config PerceptionConfig::*member, const sim::FieldListOf<Config>& (*fields)()) {
  SensorEntry e;
  e.name = name;
  e.add_fields = [name, member, fields](sim::FieldListOf<PerceptionConfig>& list) {
    list.block(name, member, fields());
  };
  e.make = [member](const PerceptionConfig& config) -> std::unique_ptr<Sensor> {
    return std::make_unique<S>(config.*member);
  };
  return e;
}

}  // namespace

const std::vector<SensorEntry>& sensorRegistry() {
  using C = PerceptionConfig;
  // The full scan is the only one that draws (noise, dropout); the map scan
  // draws nothing, so the episode's draws are those of the full scan and
  // then the tracker, as before the sensors were registered.
  static const std::vector<SensorEntry> table = {
      sensor<FullScanSensor>("lidar", &C::lidar, lidarFields),
      sensor<MapScanSensor>("map_scan", &C::map_scan, lidarFields),
  };
  return table;
}

Sensors makeSensors(const PerceptionConfig& config, const std::vector<SensorEntry>& registry) {
  Sensors sensors;
  for (const SensorEntry& line : registry) {
    sensors.push_back(line.make(config));
    LOOKOUT_CHECK(line.name == sensors.back()->name(), "the sensor of the registry's line '" + line.name +
                                                           "' reports itself as '" + sensors.back()->name() + "'");
  }
  return sensors;
}

}  // namespace lookout::perception
