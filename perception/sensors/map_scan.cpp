// The map scan into the result, where the invisible-human and passage
// detectors read it.

#include "lookout/perception/sensors/map_scan.hpp"

namespace lookout::perception {

void MapScanSensor::sense(const SensorInput& input, sim::Rng& /*rng*/, PerceptionResult& result) const {
  result.map_scan = lidar_.mapScan(input.map, input.robot);
}

}  // namespace lookout::perception
