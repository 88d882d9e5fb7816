// The control step's perception, wired in a fixed order so that the draws
// from the episode's generator (full-scan noise, then tracker noise) replay.

#include "perception/perception.hpp"

#include "sim/field_checks.hpp"

namespace lookout::perception {

const sim::FieldListOf<PerceptionConfig>& sensorFields() {
  using C = PerceptionConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("The robot's two scans, one lidar model: the full scan (walls and humans) feeds the "
                          "tracker, the map scan (the static map only) the invisible-human detector.");
    l.block("lidar", &C::lidar, lidarFields());
    l.block("map_scan", &C::map_scan, lidarFields());
    return l;
  }();
  return list;
}

const sim::FieldListOf<PerceptionConfig>& perceptionFields() {
  using C = PerceptionConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("Perception after the scans: the visible-human tracker, the invisible-human detector "
                          "and the passage detector.");
    l.boolean("enable_invisible", &C::enable_invisible)
        .means("off: no corners, invisible humans or passages (the map scan is still taken)");
    l.block("tracker", &C::tracker, trackerFields());
    l.block("invisible_humans", &C::invisible, invisibleHumanFields());
    l.block("passages", &C::passage, passageFields());
    return l;
  }();
  return list;
}

PerceptionResult detectStatic(const Lidar& map_lidar, const GridRayCaster& map, const sim::DistanceField& field,
                              const InvisibleHumanDetector& invisible, const PassageDetector& passages,
                              const Pose2& robot) {
  PerceptionResult result;
  result.map_scan = map_lidar.mapScan(map, robot);
  invisible.detect(result.map_scan, field, result);
  result.passage = passages.detect(result);
  return result;
}

namespace {

// Before the parts are built, so that an error names the block: the map
// scan's "map_scan.rays" rather than the lidar's "lidar.rays".
const PerceptionConfig& checked(const PerceptionConfig& config) {
  sim::checkFields(sensorFields(), config);
  sim::checkFields(perceptionFields(), config);
  return config;
}

}  // namespace

Perception::Perception(const PerceptionConfig& config, const sim::DistanceField& field)
    : config_(checked(config)),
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
