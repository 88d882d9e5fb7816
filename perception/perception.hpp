#pragma once
// One control step of perception, in the order of DESIGN.md's control cycle:
// the sensors of the registry (the full scan, then the map scan), the
// invisible-human and passage detectors (from the map scan) and the
// visible-human tracker (from the full scan). The episode calls update() once
// per control step; `lookout detect` calls detect() (the map scan and both
// detectors, no humans, no randomness).

#include <vector>

#include "lookout/perception/grid_ray_caster.hpp"
#include "lookout/perception/human_tracker.hpp"
#include "lookout/perception/invisible_humans.hpp"
#include "lookout/perception/passages.hpp"
#include "lookout/perception/perception_config.hpp"
#include "lookout/perception/perception_result.hpp"
#include "lookout/perception/sensors/sensor.hpp"
#include "lookout/perception/sensors/sensor_registry.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::perception {

class Perception {
 public:
  // Builds the grid caster from field.grid() and one sensor per line of
  // `registry` (a test passes a copy of sensorRegistry() with its own lines;
  // it must keep map_scan, which the detectors read). `field` must outlive
  // this object. Throws sim::ConfigError for a config the field lists
  // refuse, its field named as in sensorFields() or perceptionFields()
  // ("map_scan.rays", "tracker.min_beams").
  Perception(const PerceptionConfig& config, const sim::DistanceField& field,
             const std::vector<SensorEntry>& registry = sensorRegistry());

  // One control step at `time` (s) with the robot at `robot` and the humans
  // as the simulator has them (the tracker sees them only through the full
  // scan). The sensors draw from rng in the registry's order, then the
  // tracker (position noise). With config.enable_invisible false the map
  // scan is not cast (result.map_scan is left empty): it is the detectors'
  // laser, and noise-free, so the other readings and draws are the same.
  PerceptionResult update(double time, const Pose2& robot, const std::vector<HumanCircle>& humans, sim::Rng& rng);

  // The map scan and both detectors only (the other sensors' readings and the
  // humans left empty).
  PerceptionResult detect(const Pose2& robot) const;

  // Forgets every track (a new episode).
  void reset() { tracker_.reset(); }

  const PerceptionConfig& config() const { return config_; }
  const GridRayCaster& caster() const { return caster_; }
  const Sensors& sensors() const { return sensors_; }

 private:
  // The invisible-human and passage detectors on result.map_scan.
  void detectStatic(PerceptionResult& result) const;

  PerceptionConfig config_;
  const sim::DistanceField& field_;
  GridRayCaster caster_;
  Sensors sensors_;
  const Sensor* map_scan_ = nullptr;  // among sensors_
  HumanTracker tracker_;
  InvisibleHumanDetector invisible_;
  PassageDetector passages_;
};

}  // namespace lookout::perception
