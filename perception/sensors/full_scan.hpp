#pragma once
// The full scan (`robot.sensors.lidar`): the lidar among walls and humans,
// with its range noise and dropout. Its reading is result.full_scan, from
// which the visible-human tracker sees the humans.

#include "lookout/perception/lidar.hpp"
#include "lookout/perception/sensors/sensor.hpp"

namespace lookout::perception {

class FullScanSensor final : public Sensor {
 public:
  // Throws sim::ConfigError for a config lidarFields() refuses.
  explicit FullScanSensor(const LidarConfig& config) : lidar_(config) {}

  const char* name() const override { return "lidar"; }
  // Draws the lidar's dropout and noise, ray by ray (Lidar::fullScan).
  void sense(const SensorInput& input, sim::Rng& rng, PerceptionResult& result) const override;

 private:
  Lidar lidar_;
};

}  // namespace lookout::perception
