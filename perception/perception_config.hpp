#pragma once
// Perception's configuration: one block per sensor (the keys of
// `robot.sensors`, in the sensor registry's order) and the detectors' blocks
// (the keys of `perception:`). A sensor's block is a typed member here, as a
// cost term's is in planner::TebConfig, so that code reads
// `config.lidar.rays`; its line in sensors/sensor_registry.cpp binds the
// member to the sensor's name, field list and class.

#include "lookout/perception/human_tracker.hpp"
#include "lookout/perception/invisible_humans.hpp"
#include "lookout/perception/lidar.hpp"
#include "lookout/perception/passages.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::perception {

struct PerceptionConfig {
  // The sensors.
  LidarConfig lidar;                      // the full scan
  LidarConfig map_scan = mapScanConfig(); // the paper's custom laser
  // The detectors.
  TrackerConfig tracker;
  InvisibleHumanConfig invisible;
  PassageConfig passage;
  bool enable_invisible = true;
};

// The keys of `robot.sensors`: one block per line of sensorRegistry(), under
// the sensor's name, in the registry's order (today lidar and map_scan).
const sim::FieldListOf<PerceptionConfig>& sensorFields();
// The keys of `perception:`: enable_invisible and the blocks tracker,
// invisible_humans and passages.
const sim::FieldListOf<PerceptionConfig>& perceptionFields();

}  // namespace lookout::perception
