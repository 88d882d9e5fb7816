#pragma once
// Where a person could step out from behind each occluding corner (for
// recall): the spot nearest to the corner where the person's disc fits in
// free space, is fully hidden and is within one step of coming into view
// (the same rule as a true detection, see human_labels.hpp). Searched on a
// 5 cm grid of candidate centres up to 1.5 m from the corner, nearest first;
// a corner with no such spot (a wall too close behind it) has no emergence
// point and does not count for recall.

#include <optional>
#include <vector>

#include "lookout/groundtruth/human_labels.hpp"
#include "lookout/groundtruth/occluding_corners.hpp"

namespace lookout::groundtruth {

struct EmergencePoint {
  OccludingCorner corner;
  Vec2 position = Vec2::Zero();
};

std::optional<Vec2> emergencePoint(const sim::DistanceField& field, const Pose2& sensor, const SensorView& view,
                                   const OccludingCorner& corner, const HumanRules& rules = {});

// Every corner of the sweep within `limits` that has an emergence point.
std::vector<EmergencePoint> emergencePoints(const sim::DistanceField& field, const Sweep& sweep,
                                            const SensorView& view, const CornerLimits& limits = {},
                                            const HumanRules& rules = {});

}  // namespace lookout::groundtruth
