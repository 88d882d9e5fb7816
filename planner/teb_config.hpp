#pragma once
// The parameters of the timed-elastic-band planner (profiles smb, cohan,
// cohan-invisible): the band, the optimizer, the modes and one block per cost
// term. Plain data with defaults; each key's rule, unit,
// source and meaning are in its field list (teb_config_fields.cpp), from
// which the scenario reader, the validator and the reference are generated. Which terms a profile uses is not here
// but in TebProfile (teb_profile.hpp), so that the three profiles share every
// weight and differ only in the terms they switch on.
//
// Costs are soft penalties. A term "penalised above x with weight w" costs
// w * max(value - x, 0)^2 per pose (the squared error g2o gives TEB's edges).

#include <string>
#include <vector>

#include "sim/diff_drive.hpp"
#include "sim/field_checks.hpp"
#include "sim/geometry.hpp"
#include "sim/name_table.hpp"

namespace lookout::planner {

// The band: poses and time intervals from the robot to a local goal.
struct BandConfig {
  // m along the global path to the local goal (TEB's max_global_plan_lookahead_dist).
  double lookahead = 3.0;
  double dt_ref = 0.3;         // s, the reference time interval between poses
  // s: a pose is inserted above dt_ref + this, removed below dt_ref - this.
  double dt_hysteresis = 0.1;
  int min_poses = 3;
  int max_poses = 60;
  double dt_min = 0.02;           // s, lower bound of every interval in the solve
  // s, upper bound of every interval in the solve: a longer one would let a
  // human slip between two poses unseen by the human terms.
  double dt_max = 0.5;
  // m: a local goal this far from the last band's end starts a fresh band.
  double reinit_distance = 0.6;
  // m: a warm-started band farther than this from the global path is solved
  // alongside a fresh band from the path, and the cheaper one kept.
  double fresh_band_deviation = 1.0;
  double goal_tolerance = 0.05;   // m: this close to the goal the robot stops
};

struct OptimizerConfig {
  // NLopt gradient algorithm: "lbfgs" (the default, see teb_optimizer.hpp),
  // "tnewton", "var2", "mma", "ccsaq", "slsqp".
  std::string algorithm = "lbfgs";
  int lbfgs_storage = 10;         // L-BFGS vector storage (NLopt's set_vector_storage)
  // Outer iterations per cycle, each a resize of the band then a solve of at
  // most max_evaluations cost evaluations (TEB's no_outer_iterations).
  int outer_iterations = 2;
  int max_evaluations = 40;
  double ftol_rel = 1e-6;
  double xtol_rel = 1e-6;
  // ms of wall time per solve (NLopt's maxtime); 0 = no limit, the default:
  // a time limit makes runs depend on the machine, and Lookout replays bit
  // for bit.
  double max_time_ms = 0.0;
};

// Pass Through and Approaching Goal (paper section III).
struct ModeConfig {
  // Paper: at most 0.3 m/s while passing through; reference code: 0.2.
  double pass_through_speed = 0.3;  // m/s
  double hold_time = 3.0;           // s after the last passage detection
  double approaching_goal_distance = 1.0;  // m: nearer, the invisible-human cost is off
};

// What to do when a solve fails or gives a non-finite band.
struct FallbackConfig {
  double max_age = 1.0;  // s: the last good trajectory, shifted, is used this long after it was planned
  // A solution whose first check_poses poses (after the robot's) overlap the
  // static map is rejected, as TEB's feasibility check does.
  int check_poses = 5;
};

struct TimeTermConfig {
  double weight = 1.0;  // per second of the band's total time (sum of dt)
};

struct VelocityTermConfig {
  double weight = 100.0;  // linear and angular alike
  double margin = 0.01;   // m/s (rad/s): the penalty starts this far below the limit
};

struct AccelerationTermConfig {
  double weight = 50.0;
  double margin = 0.01;  // m/s^2 (rad/s^2) below the limit
};

// Non-holonomic kinematics: consecutive poses on a common arc, driving forwards.
struct KinematicsTermConfig {
  double weight = 1000.0;             // the arc condition (TEB's weight_kinematics_nh)
  double forward_drive_weight = 1.0;  // against driving backwards (TEB's weight_kinematics_forward_drive)
};

// Clearance from the static map (the distance field), robot surface to wall.
struct ObstacleTermConfig {
  double min_distance = 0.1;        // m
  double weight = 100.0;
  double inflation_distance = 0.4;  // m: a weaker penalty up to here
  double inflation_weight = 1.0;
};

struct PathTermConfig {
  double weight = 0.5;  // per pose, squared metres from the global path
};

// Visible humans as plain obstacles at their current position (smb).
struct HumanObstacleTermConfig {
  double min_distance = 0.1;  // m, robot surface to human disc
  double weight = 100.0;
  double inflation_distance = 0.4;
  double inflation_weight = 1.0;
};

// CoHAN: distance to each visible human's predicted pose at the pose's time.
struct HumanSafetyTermConfig {
  double min_distance = 0.6;  // m, robot surface to human disc
  double weight = 50.0;
};

// CoHAN: time to collision with each visible human, penalised below the threshold.
struct TimeToCollisionTermConfig {
  double threshold = 5.0;  // s
  double margin = 0.0;     // m added to the sum of the radii
  double weight = 2.0;
};

// CoHAN: (max((v_r - v_h) . d_rh / |d_rh|, 0) + |v_r| + 1) / |d_rh|, penalised above the threshold.
struct DirectionalTermConfig {
  double threshold = 1.0;  // 1/s
  double weight = 2.0;
  double min_distance = 0.1;  // m, |d_rh| clamped from below
};

// CoHAN: stay in a human's field of view when close.
struct VisibilityTermConfig {
  double fov = 180.0 * sim::kPi / 180.0;  // rad, the human's whole field of view
  double range = 2.5;                     // m, centre to centre: farther, no cost
  double weight = 1.0;
  double min_speed = 0.1;                 // m/s: a slower human's facing is unknown: no cost
};

// Which invisible-human cost: Paper, the paper's equation (6)
// (invisible_human_term.hpp); Stopping, Lookout's clockless form
// V (reaction_time + v_n / braking) / d, which does not reward postponing
// (invisible_human_stopping_term.hpp).
enum class InvisibleHumanFormulation { Paper, Stopping };

// The one name table: "paper", "stopping" (the scenario key's values).
const sim::NameTable<InvisibleHumanFormulation>& formulationNames();

// The paper's equation (6): V / d within the reaction time, max(V - a dt_n, 0) / d after.
struct InvisibleHumanTermConfig {
  InvisibleHumanFormulation formulation = InvisibleHumanFormulation::Paper;
  double braking = 0.6;             // m/s^2, "stopping": tuned, not the base limit (0.3): with
                                    // threshold 1 it acts within 2.5 m at 0.7 m/s
  double stopping_threshold = 1.0;  // "stopping": penalised above (a ratio of distances)
  double human_speed = 1.5;     // V, m/s. Code: 1.5; paper: 1.3
  double deceleration = 0.68;   // a, m/s^2. Code: 0.68; paper: at most 2.94 (0.3 g)
  double reaction_time = 0.5;   // s
  double threshold = 0.8;       // penalised above (code)
  double weight = 2.0;          // (code)
  double min_distance = 0.05;   // m, d clamped from below
};

// The robot's radius and limits are not here: the planner is given the
// robot's description (sim::RobotDescription) when it is built.
struct TebConfig {
  // s, the control loop's period (the episode's clock), for the safe stop's
  // deceleration.
  double control_period = 0.1;

  BandConfig band;
  OptimizerConfig optimizer;
  ModeConfig modes;
  FallbackConfig fallback;

  TimeTermConfig time;
  VelocityTermConfig velocity;
  AccelerationTermConfig acceleration;
  KinematicsTermConfig kinematics;
  ObstacleTermConfig obstacle;
  PathTermConfig path;
  HumanObstacleTermConfig human_obstacle;
  HumanSafetyTermConfig human_safety;
  TimeToCollisionTermConfig time_to_collision;
  DirectionalTermConfig directional;
  VisibilityTermConfig visibility;
  InvisibleHumanTermConfig invisible_human;
};

// The names optimizer.algorithm accepts, the default first.
const std::vector<std::string>& optimizerAlgorithmNames();

// The `planner.teb` keys (everything but the control period, which comes from
// the clock).
const sim::FieldListOf<TebConfig>& tebConfigFields();

// Throws sim::ConfigError for a value the planner cannot use: the control
// period's and the field list's rules.
void validateTebConfig(const TebConfig& config);

}  // namespace lookout::planner
