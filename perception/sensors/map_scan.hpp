#pragma once
// The map scan (`robot.sensors.map_scan`): the paper's custom laser, which
// sees the static map only and has no noise, so that invisible-human
// detection is the same on every robot. Its reading is result.map_scan, from
// which the invisible-human and passage detectors work.

#include "lookout/perception/lidar.hpp"
#include "lookout/perception/sensors/sensor.hpp"

namespace lookout::perception {

class MapScanSensor final : public Sensor {
 public:
  // Throws sim::ConfigError for a config lidarFields() refuses.
  explicit MapScanSensor(const LidarConfig& config) : lidar_(config) {}

  const char* name() const override { return "map_scan"; }
  // Draws nothing: the humans and the config's noise and dropout are ignored.
  void sense(const SensorInput& input, sim::Rng& rng, PerceptionResult& result) const override;

 private:
  Lidar lidar_;
};

}  // namespace lookout::perception
