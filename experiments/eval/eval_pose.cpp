#include "lookout/experiments/eval/eval_pose.hpp"

#include <algorithm>

namespace lookout::experiments {

int PoseVerdict::count(groundtruth::HumanLabel label) const {
  return static_cast<int>(
      std::count_if(humans.begin(), humans.end(), [&](const JudgedHuman& h) { return h.verdict.label == label; }));
}

int PoseVerdict::found() const {
  return static_cast<int>(std::count_if(emergence.begin(), emergence.end(), [](const JudgedEmergence& e) { return e.found; }));
}

bool PoseVerdict::failedDetection() const {
  return count(groundtruth::HumanLabel::False) > 0 || found() < static_cast<int>(emergence.size());
}

PoseVerdict judgePose(const perception::Perception& perception, const sim::DistanceField& field,
                      const sim::Pose2& pose, const EvalRules& rules) {
  PoseVerdict v;
  v.pose = pose;
  const perception::PerceptionResult detected = perception.detect(pose);
  for (const perception::InvisibleHuman& h : detected.invisible_humans) {
    v.humans.push_back({h.position, groundtruth::labelInvisibleHuman(field, pose, rules.view, h.position, rules.human)});
  }
  const groundtruth::Sweep sweep = groundtruth::sweepView(field.grid(), pose, rules.view);
  for (const groundtruth::EmergencePoint& p : groundtruth::emergencePoints(field, sweep, rules.view, rules.corners, rules.human)) {
    bool found = false;
    for (const perception::InvisibleHuman& h : detected.invisible_humans) {
      found = found || (h.position - p.position).norm() <= rules.match_distance;
    }
    v.emergence.push_back({p, found});
  }
  v.passage_truth = groundtruth::passageAhead(field, sweep, rules.passage);
  // The two layers name the kinds alike (none, door, pillar, wall).
  v.passage_detected = groundtruth::passageKindNames()
                           .find(perception::passageName(detected.passage.kind))
                           .value_or(groundtruth::PassageKind::None);
  return v;
}

}  // namespace lookout::experiments
