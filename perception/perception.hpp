#pragma once
// One control step of perception, in the order of DESIGN.md's control cycle:
// the full scan, the map scan, the visible-human tracker, the invisible-human
// detector and the passage detector. The episode calls update() once per
// control step; `lookout detect` calls detect() (map scan and both detectors,
// no humans, no randomness).

#include <vector>

#include "perception/grid_ray_caster.hpp"
#include "perception/human_tracker.hpp"
#include "perception/invisible_humans.hpp"
#include "perception/lidar.hpp"
#include "perception/passages.hpp"
#include "perception/perception_result.hpp"
#include "sim/distance_field.hpp"
#include "sim/field_list.hpp"
#include "sim/rng.hpp"

namespace lookout::perception {

struct PerceptionConfig {
  LidarConfig lidar;                      // the full scan
  LidarConfig map_scan = mapScanConfig(); // the paper's custom laser
  TrackerConfig tracker;
  InvisibleHumanConfig invisible;
  PassageConfig passage;
  bool enable_invisible = true;
};

// The keys of `robot.sensors`: the blocks lidar and map_scan.
const sim::FieldListOf<PerceptionConfig>& sensorFields();
// The keys of `perception:`: enable_invisible and the blocks tracker,
// invisible_humans and passages.
const sim::FieldListOf<PerceptionConfig>& perceptionFields();

// The map scan and both detectors at one robot pose.
PerceptionResult detectStatic(const Lidar& map_lidar, const GridRayCaster& map, const sim::DistanceField& field,
                              const InvisibleHumanDetector& invisible, const PassageDetector& passages,
                              const Pose2& robot);

class Perception {
 public:
  // Builds the grid caster from field.grid(); `field` must outlive this
  // object. Throws sim::ConfigError for a config the field lists refuse,
  // its field named as in sensorFields() or perceptionFields()
  // ("map_scan.rays", "tracker.min_beams").
  Perception(const PerceptionConfig& config, const sim::DistanceField& field);

  // One control step at `time` (s) with the robot at `robot` and the humans
  // as the simulator has them (the tracker sees them only through the full
  // scan). Draws scan noise, dropout and position noise from rng.
  PerceptionResult update(double time, const Pose2& robot, const std::vector<HumanCircle>& humans, sim::Rng& rng);

  // Map scan and both detectors only (full scan and humans left empty).
  PerceptionResult detect(const Pose2& robot) const;

  // Forgets every track (a new episode).
  void reset() { tracker_.reset(); }

  const PerceptionConfig& config() const { return config_; }
  const GridRayCaster& caster() const { return caster_; }
  const Lidar& lidar() const { return lidar_; }
  const Lidar& mapLidar() const { return map_lidar_; }

 private:
  PerceptionConfig config_;
  const sim::DistanceField& field_;
  GridRayCaster caster_;
  Lidar lidar_;
  Lidar map_lidar_;
  HumanTracker tracker_;
  InvisibleHumanDetector invisible_;
  PassageDetector passages_;
};

}  // namespace lookout::perception
