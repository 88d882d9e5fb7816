#pragma once
// The `simple` profile: pure pursuit on the global path within the robot's
// speed limits, turning in place when the path is far off the heading, slowing
// towards the goal, and slowing then stopping for a visible human close ahead.
// It knows nothing of invisible humans, and it predicts nobody: the baseline
// of the paper's comparison. Three rules keep it from hitting walls and from
// standing for good in front of a person.
//
// Human ahead: a visible human ahead of the robot's centre (in the half-plane
// its heading faces) whose disc comes within robot radius + corridor_margin of
// the way ahead scales the speed by
// clamp((gap - stop_distance) / (slow_distance - stop_distance), 0, 1), gap
// measured surface to surface. The way ahead is the chord from the robot to
// the carrot, then the path on from the carrot, as far as a human slowing the
// robot could stand beside it (slow_distance + 2 (robot radius + human radius)
// + corridor_margin along the path from the robot). The nearest such human
// decides. (It was a straight corridor along the heading: a person standing
// where the path turns away, as at the end of the ward's corridor, held the
// robot for good.)
//
// Giving way: a robot held by a human ahead for yield_after seconds (held:
// the human keeps it under held_speed, at a stop or creeping at the stop
// distance) either goes round them or backs away.
// - Going round: when that human is standing (moved less than
//   pass_still_speed times the time it has held the robot; the tracker's
//   velocity, from successive noisy positions, cannot tell), the robot follows
//   a detour instead of the path: the path itself, each point moved sideways
//   (along the path's normal there) by a share of the offset that puts the
//   robot pass_distance = robot radius + human radius + pass_gap beside the
//   human, on one side or the other. The share is 1 from pass_distance before
//   the human's projection onto the path to pass_distance past it, and ramps
//   linearly from 0 over ramp = max(|offset|, 0.3 m) before it (from the
//   robot, when it is nearer than that) and over 2 ramp after it (back onto
//   the path at 27 degrees, not 45: from 45 the PR2's slowly turning base
//   weaved about the path for 5 m);
//   the detour runs on unshifted for 3 m. A side
//   is taken only when every leg of its detour keeps the robot radius +
//   clearance_margin from the walls (the distance field) and the human outside
//   the way (robot radius + corridor_margin + human radius from every leg);
//   of two, the one with the more wall clearance beside the human. The detour
//   ends once the robot is past its ramp back (or more than 1 m off it);
//   while on it, "human ahead" applies along it, so anyone else on it stops
//   the robot as on the path.
// - Pulling over (pull_over): otherwise (the human is walking, or neither side
//   is clear) the robot backs at up to max_backward to a spot behind it and
//   aside, away from the human (planner/pull_over.hpp), and waits there until they
//   are past (behind the robot along the path's direction at its projection,
//   or out of sight), or have turned back (pull_over_turned_back farther off
//   than the nearest they came), or pull_over_wait seconds are over, then
//   follows the path again (and is held, and gives way, afresh). (Without the
//   turned-back rule, in the hospital corridor the robot pulled over where
//   the person pacing there turns round, and waited for her to pass, which
//   she never did, to the time limit in 11 runs of 20.)
// - Backing away: with no such spot, the robot backs straight away at
//   yield_speed for yield_time seconds, while the way behind stays clear of
//   walls, then waits again.
// Without them a person coming head-on through a door and the robot stopped in
// it stand facing each other until the time limit (the social force holds the
// person as the stop holds the robot). Backing away alone did not end that at
// the blind L-corner (l_corner): the person, pressed to the inner wall by the
// robot's social force against the pull of her route, stands in the robot's
// way; the robot backed off, crept back to the stop distance, and the two held
// each other until the time limit (the creep reset the hold, so it never gave
// way again).
//
// Admissible speed (with admissible_speed, as the band planner's fallback and
// DWA's admissible velocities): the forward speed is lowered (bisection, to
// 1 % of it) until the command, reached from the robot's present twist within
// the acceleration limits and held for one control period (0.1 s), then braked
// to rest at max_linear_accel with the turn rate kept, keeps the robot's centre
// at least min(robot radius + clearance_margin, its clearance now) from the
// walls; the turn rate of the uncut command is kept. Pure pursuit on a base
// that turns up slowly (0.4 rad/s^2) swings wide out of a tight turn: it
// touched a door jamb of the office in 3 of 10 runs.

#include <optional>
#include <string>
#include <vector>

#include "lookout/planner/admissible_speed.hpp"
#include "lookout/planner/local_planner.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::planner {

struct SimpleFollowerConfig {
  double lookahead = 0.8;    // m along the path from the robot's projection onto it
  // The lookahead shrinks (halving, down to min_lookahead) while the chord to
  // the carrot passes closer than the robot's radius plus clearance_margin to a
  // wall: pure pursuit cuts corners by up to about lookahead / 3, which a 1 m
  // door does not leave room for.
  double min_lookahead = 0.2;   // m
  double clearance_margin = 0.05;  // m
  double turn_in_place_angle = 60.0 * sim::kPi / 180.0;  // rad: carrot further off turns in place
  double turn_gain = 2.0;        // rad/s per rad of heading error, turning in place
  double goal_tolerance = 0.1;   // m: this close to the path's end, stop
  double goal_decel = 0.25;      // m/s^2: speed <= sqrt(2 goal_decel distance-to-goal)
  double slow_distance = 2.0;    // m, surface to surface: a human nearer ahead slows the robot
  double stop_distance = 0.8;    // m, surface to surface: nearer, the robot stops
  double corridor_margin = 0.1;  // m added to the robot radius on each side
  double yield_after = 1.0;      // s held at a stop by a human before backing away (0: never)
  double held_speed = 0.05;      // m/s: a human ahead keeping the robot slower than this holds it
  double yield_speed = 0.2;      // m/s backwards (at most the robot's max_backward)
  double yield_time = 2.0;       // s of backing away each time
  double pass_still_speed = 0.25;  // m/s: held by a human slower than this, go round them (0: never)
  double pass_gap = 0.2;           // m, surface to surface, kept from the human going round
  bool pull_over = true;           // give way to a walking human by backing aside (pull_over.hpp)
  double pull_over_wait = 8.0;     // s at most, pulled over, before following the path again
  // m: pulled over, follow the path again once the human given way to, not
  // yet past, is this much farther off than the nearest they came (they
  // turned back; 0: wait for them to pass or for pull_over_wait).
  double pull_over_turned_back = 0.5;
  bool admissible_speed = true;    // lower the speed until braking to rest keeps off the walls
  double plan_horizon = 2.0;     // s, the reported trajectory
  double plan_dt = 0.1;          // s between its poses
};

// The `planner.simple` keys.
const sim::FieldListOf<SimpleFollowerConfig>& simpleFollowerFields();

// The human ahead that slows the robot the most (see the top of the file).
struct HumanAhead {
  double scale = 1.0;  // speed factor in [0, 1]
  int index = -1;      // into the humans given; -1 when none slows the robot
};

// The way ahead for a robot at `robot` following `route`: the robot, the
// carrot (carrot_arc along route), then the route on to arc end_arc.
std::vector<Vec2> wayAhead(const Vec2& robot, const std::vector<Vec2>& route, double carrot_arc, double end_arc);

// The speed factor for the visible humans ahead of a robot of this radius at
// this pose on its route (see the top of the file): route_arc is the robot's
// projection onto the route, carrot_arc the carrot's.
HumanAhead humanAhead(const Pose2& pose, double robot_radius, const std::vector<Vec2>& route, double route_arc,
                      double carrot_arc, const std::vector<PlannedHuman>& humans, const SimpleFollowerConfig& config);

// The detour round a standing human (see "Going round" at the top of the
// file): the robot's position, then the shifted path every 0.1 m of the path
// from the robot's projection onto it on to 3 m past the ramp back; empty when
// neither side is clear (or there is no room to move over before the human,
// or the field is null). pass_end is set to the detour's length up to the end
// of the ramp back.
std::vector<Vec2> passingDetour(const Vec2& robot, const std::vector<Vec2>& path, const PlannedHuman& human,
                                double robot_radius, const SimpleFollowerConfig& config,
                                const sim::DistanceField* field, double* pass_end);


class SimpleFollower : public LocalPlanner {
 public:
  // Drives within the robot's limits: its speed and turn rate, and its
  // angular acceleration, below which the turn rate is kept low enough to
  // stop at the carrot's bearing (|w| <= sqrt(2 accel |heading error|)), so
  // that a slow-turning base does not overshoot and weave. Throws
  // sim::ConfigError for a parameter its field list's rules refuse, or a
  // robot sim::checkRobotDescription refuses.
  SimpleFollower(const SimpleFollowerConfig& config, const sim::RobotDescription& robot);

  LocalPlannerOutput plan(const LocalPlannerInput& input) override;
  std::string name() const override { return "simple"; }

  const SimpleFollowerConfig& config() const { return config_; }
  const sim::RobotDescription& robot() const { return robot_; }

 private:
  // The command while giving way: backwards while the way behind is clear, else a stop.
  Twist yieldCommand(const LocalPlannerInput& input) const;
  // Pulled over: true once the human given way to, not yet past, is
  // pull_over_turned_back farther off than the nearest they came (which it
  // keeps up to date).
  bool holderTurnedBack(const LocalPlannerInput& input);
  // Pulled over: back to the spot (braking kept off the walls), then stand.
  LocalPlannerOutput pullOverOutput(const LocalPlannerInput& input) const;

  SimpleFollowerConfig config_;
  sim::RobotDescription robot_;
  double held_since_ = -1.0;   // s: since when a human ahead holds the robot at a stop (-1: not held)
  double yield_until_ = -1.0;  // s: backing away until then
  int holder_id_ = -1;         // the human holding the robot (-1: none yet)
  Vec2 holder_from_ = Vec2::Zero();  // where it was, and when, as it began to
  double holder_since_ = 0.0;        // hold the robot: its speed over the hold
  std::vector<Vec2> detour_;   // going round a standing human: the route instead of the path (empty: none)
  double detour_end_ = 0.0;    // m along detour_: past this the detour is over
  std::optional<Vec2> pull_over_spot_;  // pulling over: where to (none: not pulling over)
  double pull_over_until_ = -1.0;       // s: pulled over until then at most
  int pull_over_holder_ = -1;           // the human given way to
  double pull_over_nearest_ = 0.0;      // m: the nearest they came, centre to centre, while pulled over
};

}  // namespace lookout::planner
