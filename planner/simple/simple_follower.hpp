#pragma once
// The `simple` profile: pure pursuit on the global path within the robot's
// speed limits, turning in place when the path is far off the heading, slowing
// towards the goal, and slowing then stopping for a visible human close ahead.
// It knows nothing of invisible humans: the baseline of the paper's comparison.
//
// Human ahead: a visible human whose disc overlaps the forward corridor (ahead of
// the robot's centre, half-width robot radius + corridor_margin) scales the
// speed by clamp((gap - stop_distance) / (slow_distance - stop_distance), 0, 1),
// gap measured surface to surface. The nearest such human decides.
//
// Giving way: a robot held at a stop by a human ahead for yield_after seconds
// backs straight away from them at yield_speed for yield_time seconds, while
// the way behind stays clear of walls, then waits again. Without it, a person
// coming head-on through a door and the robot stopped in it stand facing each
// other until the time limit (the social force holds the person as the stop
// holds the robot).

#include <string>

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
  double yield_after = 2.0;      // s held at a stop by a human before backing away (0: never)
  double yield_speed = 0.2;      // m/s backwards (at most the robot's max_backward)
  double yield_time = 2.0;       // s of backing away each time
  double plan_horizon = 2.0;     // s, the reported trajectory
  double plan_dt = 0.1;          // s between its poses
};

// The `planner.simple` keys.
const sim::FieldListOf<SimpleFollowerConfig>& simpleFollowerFields();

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

  SimpleFollowerConfig config_;
  sim::RobotDescription robot_;
  double held_since_ = -1.0;   // s: since when a human ahead holds the robot at a stop (-1: not held)
  double yield_until_ = -1.0;  // s: backing away until then
};

// The speed factor in [0, 1] for the visible humans ahead of a robot of this
// radius at this pose (see the top of the file).
double humanSpeedScale(const Pose2& pose, double robot_radius, const std::vector<PlannedHuman>& humans,
                       const SimpleFollowerConfig& config);

}  // namespace lookout::planner
