#include "lookout/groundtruth/human_labels.hpp"

namespace lookout::groundtruth {

const sim::NameTable<HumanLabel>& humanLabelNames() {
  static const sim::NameTable<HumanLabel> table{
      {HumanLabel::True, "true"}, {HumanLabel::Overlap, "overlap"}, {HumanLabel::False, "false"}};
  return table;
}

const sim::NameTable<HumanReason>& humanReasonNames() {
  static const sim::NameTable<HumanReason> table{{HumanReason::Hidden, "hidden"},
                                                 {HumanReason::TouchesObstacle, "touches_obstacle"},
                                                 {HumanReason::InView, "in_view"},
                                                 {HumanReason::InWall, "in_wall"},
                                                 {HumanReason::FarFromView, "far_from_view"}};
  return table;
}

HumanVerdict labelInvisibleHuman(const sim::DistanceField& field, const Pose2& sensor, const SensorView& view,
                                 const Vec2& centre, const HumanRules& rules) {
  const sim::OccupancyGrid& grid = field.grid();
  if (grid.blockedAt(centre)) return {HumanLabel::False, HumanReason::InWall};
  if (discInView(grid, sensor, view, centre, rules.radius)) return {HumanLabel::False, HumanReason::InView};
  if (field.clearance(centre) < rules.radius) return {HumanLabel::Overlap, HumanReason::TouchesObstacle};
  if (!discInView(grid, sensor, view, centre, rules.radius + rules.step)) {
    return {HumanLabel::False, HumanReason::FarFromView};
  }
  return {HumanLabel::True, HumanReason::Hidden};
}

}  // namespace lookout::groundtruth
