#pragma once
// One robot pose judged: perception's detectors (the map scan, Algorithm 1,
// the passage test) against the referee (groundtruth/). Per detected
// invisible human its label; per emergence point whether a detection lies
// within match_distance of it (recall); the passage the referee sees ahead
// and the one the detector reports.

#include <string>
#include <vector>

#include "lookout/groundtruth/emergence_points.hpp"
#include "lookout/groundtruth/human_labels.hpp"
#include "lookout/groundtruth/passage_labels.hpp"
#include "lookout/perception/perception.hpp"
#include "lookout/sim/distance_field.hpp"

namespace lookout::experiments {

struct EvalRules {
  groundtruth::SensorView view;        // 270 deg, 7 m (the map scan's)
  groundtruth::HumanRules human;       // 0.3 m disc, 0.6 m step
  groundtruth::CornerLimits corners;   // 0.5 m gap, 5 m, +-90 deg (reference code)
  groundtruth::PassageRules passage;   // 3 m ahead (issue 12)
  double match_distance = 1.0;         // m from an emergence point to count it found (issue 12)
};

struct JudgedHuman {
  sim::Vec2 position = sim::Vec2::Zero();
  groundtruth::HumanVerdict verdict;
};

struct JudgedEmergence {
  groundtruth::EmergencePoint point;
  bool found = false;
};

struct PoseVerdict {
  std::string map_set;
  std::string map;
  sim::Pose2 pose;
  std::vector<JudgedHuman> humans;
  std::vector<JudgedEmergence> emergence;
  groundtruth::PassageTruth passage_truth;
  groundtruth::PassageKind passage_detected = groundtruth::PassageKind::None;

  int count(groundtruth::HumanLabel label) const;
  int found() const;
  // Table I's failure: a false detection or a missed emergence point.
  bool failedDetection() const;
  // Table II's: the detector's passage kind is not the referee's.
  bool failedPassage() const { return passage_detected != passage_truth.kind; }
  bool failed() const { return failedDetection() || failedPassage(); }
};

PoseVerdict judgePose(const perception::Perception& perception, const sim::DistanceField& field,
                      const sim::Pose2& pose, const EvalRules& rules = {});

}  // namespace lookout::experiments
