#pragma once
// The parameters of the timed-elastic-band planner (profiles smb, cohan,
// cohan-invisible): the band, the optimizer, the modes, the fallback and one
// block per cost term. Plain data with defaults; each key's rule, unit,
// source and meaning are in its field list, from which the scenario reader,
// the validator and the reference are generated: the planner's own blocks in
// teb_config_fields.cpp, each cost term's block (its struct and its list) in
// the term's own files, added to tebConfigFields() in the order of the
// cost-term registry (cost_term_registry.cpp). Which terms a profile uses is
// not here but in what the profile knows (teb_profile.hpp), so that the
// three profiles share every weight and differ only in their terms.
//
// Costs are soft penalties. A term "penalised above x with weight w" costs
// w * max(value - x, 0)^2 per pose (the squared error g2o gives TEB's edges).

#include <string>
#include <limits>
#include <vector>

#include "lookout/planner/band/terms/acceleration_term.hpp"
#include "lookout/planner/band/band.hpp"
#include "lookout/planner/band/band_pull_over.hpp"
#include "lookout/planner/band/keep_right.hpp"
#include "lookout/planner/band/patience.hpp"
#include "lookout/planner/band/terms/directional_term.hpp"
#include "lookout/planner/band/terms/human_obstacle_term.hpp"
#include "lookout/planner/band/terms/human_safety_term.hpp"
#include "lookout/planner/band/terms/invisible_human_term.hpp"
#include "lookout/planner/band/terms/kinematics_term.hpp"
#include "lookout/planner/band/terms/obstacle_term.hpp"
#include "lookout/planner/band/terms/path_term.hpp"
#include "lookout/planner/band/terms/time_term.hpp"
#include "lookout/planner/band/terms/time_to_collision_term.hpp"
#include "lookout/planner/band/terms/velocity_term.hpp"
#include "lookout/planner/band/terms/visibility_term.hpp"
#include "lookout/sim/field_checks.hpp"
#include "lookout/sim/field_list.hpp"

namespace lookout::planner {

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
  // Within pass_through_distance of the passage's invisible humans the robot
  // is held to pass_through_speed; farther it may go faster, on a braking
  // curve (pass_through_braking) that reaches that speed at that distance.
  // Infinity: the paper's cap at every distance.
  double pass_through_distance = std::numeric_limits<double>::infinity();  // m
  double pass_through_braking = 0.3;  // m/s^2
  double hold_time = 3.0;           // s after the last passage detection
  // The paper switches the invisible-human cost off in Pass Through; true
  // keeps it on there (Approaching Goal still switches it off).
  bool invisible_cost_in_pass_through = false;
  double approaching_goal_distance = 1.0;  // m: nearer, the invisible-human cost is off
};

// What to do when a solve fails or gives a non-finite band.
struct FallbackConfig {
  double max_age = 1.0;  // s: the last good trajectory, shifted, is used this long after it was planned
  // A solution whose first check_poses poses (after the robot's) overlap the
  // static map is rejected, as TEB's feasibility check does.
  int check_poses = 5;
  // m: the shifted trajectory is replayed, and a solved command's speed kept,
  // only while braking to rest from it keeps the robot this far clear of the
  // walls beyond its radius (the distance field is exact to a cell, Box2D's
  // contact has a skin).
  double wall_margin = 0.05;
  // The solved command's speed is lowered, when it must be, until braking to
  // rest from it keeps the robot off the walls (as DWA's admissible
  // velocities): a swerve round a person cannot end on a wall.
  bool admissible_speed = true;
  // m, surface to surface: the solved command's speed is lowered, when it
  // must be, until braking from it comes no nearer a person than this, or
  // than braking at once does (planner/people_gap.hpp); 0: no such check.
  double people_margin = 0.2;
  // s: over that braking, people walk on at their velocity this long, then
  // stand (0: they stand; with 0.5 cohan-invisible braked in front of the
  // L-corner's person, and she walked into it: 5 -> 17 runs of 20 touching).
  double people_prediction = 0.0;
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
  PatienceConfig patience;
  KeepRightConfig keep_right;
  BandPullOverConfig pull_over;

  // One block per cost term, named by its `planner.teb.<name>` key (the
  // registry's order).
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
