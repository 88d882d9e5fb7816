#pragma once
// The one table of the robot's sensors (sensor_registry.cpp), one line per
// sensor, in the order they sense each control step (which fixes the order of
// their draws from the episode's generator):
//   - its name, the `robot.sensors.<name>` key of its config block and the
//     name its Sensor reports (checked when the sensors are made);
//   - its config block's field list, which sensorFields() adds, in the
//     table's order, under the sensor's name;
//   - its factory from the perception config.
// A sensor is its own files (its class and, if new, its config struct and
// field list), its block in PerceptionConfig and its line here; its reading
// goes to PerceptionResult::extra_scans unless a detector reads it. The
// registry test checks every line, so a new sensor touches nothing else. The
// sensors are listed here rather than registering themselves from their own
// files: a static library drops the objects nothing refers to, and with them
// their registration.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lookout/perception/perception_config.hpp"
#include "lookout/perception/sensors/sensor.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::perception {

struct SensorEntry {
  std::string name;
  // Adds the `<name>` block, the sensor's own field list, to sensorFields().
  std::function<void(sim::FieldListOf<PerceptionConfig>&)> add_fields;
  std::function<std::unique_ptr<Sensor>(const PerceptionConfig&)> make;
};

using Sensors = std::vector<std::unique_ptr<Sensor>>;

// Every sensor, in the order they sense.
const std::vector<SensorEntry>& sensorRegistry();

// One sensor per line of `registry`, in its order. A sensor reporting a name
// other than its line's is a programmer's error (sim::ProgrammerError).
Sensors makeSensors(const PerceptionConfig& config, const std::vector<SensorEntry>& registry = sensorRegistry());

}  // namespace lookout::perception
