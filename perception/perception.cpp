// The control step's perception, wired in a fixed order so that the draws
// from the episode's generator (the sensors' noise in the registry's order,
// then the tracker's) replay.

#include "lookout/perception/perception.hpp"

#include <algorithm>
#include <string>

#include "lookout/sim/field_checks.hpp"
#include "lookout/sim/programmer_error.hpp"

namespace lookout::perception {

namespace {

// Before the parts are built, so that an error names the block: the map
// scan's "map_scan.rays" rather than the lidar's "lidar.rays".
const PerceptionConfig& checked(const PerceptionConfig& config) {
  sim::checkFields(sensorFields(), config);
  sim::checkFields(perceptionFields(), config);
  return config;
}

const Sensor* named(const Sensors& sensors, const std::string& name) {
  const auto found = std::find_if(sensors.begin(), sensors.end(),
                                  [&](const std::unique_ptr<Sensor>& s) { return name == s->name(); });
  LOOKOUT_CHECK(found != sensors.end(), "perception's sensors have no '" + name + "', which the detectors read");
  return found->get();
}

}  // namespace

Perception::Perception(const PerceptionConfig& config, const sim::DistanceField& field,
                       const std::vector<SensorEntry>& registry)
    : config_(checked(config)),
      field_(field),
      caster_(field.grid()),
      sensors_(makeSensors(config, registry)),
      map_scan_(named(sensors_, "map_scan")),
      tracker_(config.tracker, &field),
      invisible_(config.invisible),
      passages_(config.passage) {}

void Perception::detectStatic(PerceptionResult& result) const {
  invisible_.detect(result.map_scan, field_, result);
  result.passage = passages_.detect(result, field_);
}

PerceptionResult Perception::update(double time, const Pose2& robot, const std::vector<HumanCircle>& humans,
                                    sim::Rng& rng) {
  PerceptionResult result;
  const SensorInput input{time, robot, humans, caster_};
  for (const auto& sensor : sensors_) {
    // The map scan feeds the detectors alone, and draws nothing from rng.
    if (sensor.get() == map_scan_ && !config_.enable_invisible) continue;
    sensor->sense(input, rng, result);
  }
  if (config_.enable_invisible) detectStatic(result);
  result.humans = tracker_.update(time, result.full_scan, humans, rng);
  return result;
}

PerceptionResult Perception::detect(const Pose2& robot) const {
  PerceptionResult result;
  const std::vector<HumanCircle> no_humans;
  sim::Rng unused;  // the map scan draws nothing
  map_scan_->sense(SensorInput{0.0, robot, no_humans, caster_}, unused, result);
  detectStatic(result);
  return result;
}

}  // namespace lookout::perception
