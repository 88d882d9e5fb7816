#pragma once
// Pulling over: how the simple follower gives way to a person walking towards
// it where the two cannot pass side by side.
//
// A 2 m corridor between walls 0.2 m thick leaves 1.8 m; a PR2 of radius 0.34
// on its centre line leaves 0.56 m on either side, less than a person's 0.6 m
// width: she cannot get past, and backing straight away down the corridor
// only leads her on, the robot's push holding her back as it goes (the blind
// L-corner: she followed it for up to 30 s). So the robot backs to a spot
// aside instead, on the side away from her, and waits there for her to pass.
//
// The spot: from the robot's centre, `aside` metres behind it and as many to
// one side, for aside from 1 m down to 0.3 m in steps of 5 cm, the first
// whose chord from the robot keeps min(clearance, the robot's clearance now)
// from the walls and whose point keeps `clearance`, that is no nearer the
// holder than the robot is, and whose way is clear (pullOverWayClear). None: no spot (the follower backs straight away).
//
// The side: `moved` is how far the holder went while holding the robot. A
// holder who moved 0.1 m or more, and not towards the robot (more than 60
// degrees off the line to it), is crossing its way: the robot pulls over to
// the side she is moving away from, behind her (a person crossing a corridor
// into a door held the robot; pulled over away from her, it stood in that
// door). Otherwise (standing, or coming at it) the side away from her: her
// offset across the robot's heading tells it; within 5 cm of its line, the
// robot's right, as people keep to the right.

#include <optional>
#include <vector>

#include "lookout/planner/local_planner.hpp"

#include "lookout/sim/diff_drive.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

using sim::Pose2;
using sim::Twist;
using sim::Vec2;

std::optional<Vec2> pullOverSpot(const Pose2& pose, double robot_radius, const Vec2& holder, const Vec2& moved,
                                 double clearance, double gap, const std::vector<PlannedHuman>& humans,
                                 const sim::DistanceField& field);

// True unless a human the robot would move towards (ahead of it along the
// chord to the spot) has their disc within `gap` of the robot's along that
// chord; while one has, the robot waits. (The holder, on the far side of the
// robot from the spot, is not in the way; should they come round it, they are.)
bool pullOverWayClear(const Vec2& robot, double robot_radius, const Vec2& spot, double gap,
                      const std::vector<PlannedHuman>& humans);

// How to back to the spot: turning on the spot (at turn_gain per rad of
// error, no faster than the base can stop at the bearing) while the spot is
// more than turn_in_place_angle off the robot's back, else backing on the
// arc through it (pure pursuit in reverse) at up to `speed`, slowing to stop
// there (speed at most sqrt(2 decel distance)). A stop within 5 cm of it.
Twist pullOverCommand(const Pose2& pose, const Vec2& spot, double speed, double decel,
                      const sim::DiffDriveLimits& limits, double turn_in_place_angle, double turn_gain);

// Within 5 cm of the spot.
bool atPullOverSpot(const Pose2& pose, const Vec2& spot);

}  // namespace lookout::planner
