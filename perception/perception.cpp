// The control step's perception, wired in a fixed order so that the draws
// from the episode's generator (full-scan noise, then tracker noise) replay.

#include "perception/perception.hpp"

namespace lookout::perception {

PerceptionResult detectStatic(const Lidar& map_lidar, const GridRayCaster& map, const sim::DistanceField& field,
                              const InvisibleHumanDetector& invisible, const PassageDetector& passages,
                              const Pose2& robot) {
  PerceptionResult result;
  result.map_scan = map_lidar.mapScan(map, robot);
  invisible.detect(result.map_scan, field, result);
  result.passage = passages.detect(result);
  return result;
}

Perception::Perception(const PerceptionConfig& config, const sim::DistanceField& field)
    : config_(config),
      field_(field),
      caster_(field.grid()),
      lidar_(config.lidar),
      map_lidar_(config.map_scan),
      tracker_(config.tracker),
      invisible_(config.invisible),
      passages_(config.passage) {}

PerceptionResult Perception::update(double time, const Pose2& robot, const std::vector<HumanCircle>& humans,
                                    sim::Rng& rng) {
  PerceptionResult result;
  if (config_.enable_invisible) {
    result = detectStatic(map_lidar_, caster_, field_, invisible_, passages_, robot);
  } else {
    result.map_scan = map_lidar_.mapScan(caster_, robot);
  }
  result.full_scan = lidar_.fullScan(caster_, robot, humans, rng);
  result.humans = tracker_.update(time, result.full_scan, humans, rng);
  return result;
}

PerceptionResult Perception::detect(const Pose2& robot) const {
  return detectStatic(map_lidar_, caster_, field_, invisible_, passages_, robot);
}

}  // namespace lookout::perception
