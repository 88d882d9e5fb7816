#pragma once
// Pulling over: how a robot gives way to a person walking towards it where
// the two cannot pass side by side (the simple follower, and the band
// planner's planner/band/band_pull_over.hpp).
//
// A 2 m corridor between walls 0.2 m thick leaves 1.8 m; a PR2 of radius 0.34
// on its centre line leaves 0.56 m on either side, less than a person's 0.6 m
// width: she cannot get past, and backing straight away down the corridor
// only leads her on, the robot's push holding her back as it goes (the blind
// L-corner: she followed it for up to 30 s). So the robot backs to a spot
// aside instead, on the side away from her, and waits there for her to pass.
//
// The spot: from the robot's centre, `aside` metres behind it (against its
// heading: the base backs straight there, or on a gentle arc, at once) and
// as many to one side, for aside from 1 m down to 0.3 m in steps of 5 cm, the
// first whose chord from the robot keeps min(clearance, the robot's clearance
// now) from the walls and whose point keeps `clearance`, and whose way is
// clear (pullOverWayClear). The side is taken only if the way to it leads
// within 60 degrees of straight away from the holder, so that the gap to her
// opens from the first step (a robot turned towards the inner corner,
// pulling over on a way square to the line to her, was walked into before it
// got there). None: no spot. (A spot straight aside of the line to the
// person, tried too, made the PR2 turn on the spot for two seconds first,
// and she reached it meanwhile; falling back on the other side, tried too,
// backed the robot along her way, as backing straight does.)
//
// The side: the robot's right, so that the two pass left shoulder to left
// shoulder, each keeping to the right (the social force's evasion,
// agents/social_force.hpp, passes on the right too). But a holder who moved
// 0.1 m or more (`moved`, how far she went while holding the robot), not
// towards the robot (more than 60 degrees off the line to it), is crossing
// its way: the side she moves away from, behind her (a person crossing a
// corridor into a door held the robot; pulled over the other way, it stood
// in that door).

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

// How to back to the spot: backing on the arc through it (pure pursuit in
// reverse) at up to `speed`, slowing to stop there (speed at most
// sqrt(2 decel distance)), the speed lowered where the arc would turn faster
// than the base can (or than it can stop turning at the bearing); turning
// on the spot (at turn_gain per rad, as fast) only while the spot is more
// than 90 degrees off the robot's back. (With the follower's 60 degrees the
// base, still turning the other way as it began, swung past 60 and stood
// turning on the spot while the person reached it.) A stop within 5 cm of it.
Twist pullOverCommand(const Pose2& pose, const Vec2& spot, double speed, double decel,
                      const sim::DiffDriveLimits& limits, double turn_gain);

// True when the person with id `holder_id` is past the robot (behind it
// along the global path's direction where the robot is) or out of sight.
bool pullOverHolderPast(const LocalPlannerInput& input, int holder_id);

// This cycle's command, pulled over towards `spot`: a stop while someone is
// in the way (pullOverWayClear with `gap`); else pullOverCommand at up to
// the base's max_backward, its speed lowered (with a field and
// keep_off_walls) until braking from the twist the robot has keeps
// `clearance` (brakingKeepsClear over `period`; not from the command: backing
// at 0.4 m/s the base still goes 0.27 m whatever is commanded, and the ward's
// runs touched a wall).
Twist pullOverStep(const LocalPlannerInput& input, const Vec2& spot, double robot_radius,
                   const sim::DiffDriveLimits& limits, double gap, double decel, double turn_gain, double clearance,
                   double period, bool keep_off_walls = true);

}  // namespace lookout::planner
