#pragma once
// The referee's verdict on one detected invisible human (the issue's
// definition, after the paper's Table I): true when the disc is fully
// hidden, fits in free space and is within one step of coming into view;
// overlap when it is hidden but touches an obstacle (the paper's "overlap");
// false when some of it is in view, its centre is in a wall, or it is more
// than a step from view (no one could emerge from there soon).

#include "lookout/groundtruth/sensor_view.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/name_table.hpp"

namespace lookout::groundtruth {

enum class HumanLabel { True, Overlap, False };
const sim::NameTable<HumanLabel>& humanLabelNames();

// Why the label is what it is.
enum class HumanReason { Hidden, TouchesObstacle, InView, InWall, FarFromView };
const sim::NameTable<HumanReason>& humanReasonNames();

struct HumanVerdict {
  HumanLabel label = HumanLabel::False;
  HumanReason reason = HumanReason::InWall;
};

struct HumanRules {
  double radius = 0.3;  // m, the paper's h_rad
  double step = 0.6;    // m, one walking step (issue 12)
};

HumanVerdict labelInvisibleHuman(const sim::DistanceField& field, const Pose2& sensor, const SensorView& view,
                                 const Vec2& centre, const HumanRules& rules = {});

}  // namespace lookout::groundtruth
