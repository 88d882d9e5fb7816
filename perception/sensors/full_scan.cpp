// The full scan into the result, where the tracker reads it.

#include "lookout/perception/sensors/full_scan.hpp"

namespace lookout::perception {

void FullScanSensor::sense(const SensorInput& input, sim::Rng& rng, PerceptionResult& result) const {
  result.full_scan = lidar_.fullScan(input.map, input.robot, input.humans, rng);
}

}  // namespace lookout::perception
