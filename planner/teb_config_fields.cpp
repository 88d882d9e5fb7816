// The band planner's field list: every `planner.teb.*` key with its rule,
// unit, source and meaning. The struct (teb_config.hpp) holds the defaults.

#include "planner/teb_config.hpp"

#include <cmath>

namespace lookout::planner {

namespace {

using sim::FieldListOf;
using sim::FieldSource;
using sim::atLeast;
using sim::between;
using sim::nonNegative;
using sim::positive;

const FieldListOf<BandConfig>& bandFields() {
  static const FieldListOf<BandConfig> list = [] {
    FieldListOf<BandConfig> l("The band: poses and time intervals from the robot to a local goal.");
    l.number("lookahead", &BandConfig::lookahead, positive()).unitIs("m")
        .means("distance along the global path to the local goal")
        .from(FieldSource::ReferenceCode, "TEB's max_global_plan_lookahead_dist");
    l.number("dt_ref", &BandConfig::dt_ref, positive()).unitIs("s")
        .means("reference time interval between poses").from(FieldSource::ReferenceCode, "TEB's dt_ref");
    l.number("dt_hysteresis", &BandConfig::dt_hysteresis, nonNegative()).unitIs("s")
        .means("a pose is inserted above dt_ref + this, removed below dt_ref - this")
        .from(FieldSource::ReferenceCode, "TEB's dt_hysteresis");
    l.integer("min_poses", &BandConfig::min_poses, between(3, 1000))
        .means("fewest poses in the band (the robot's, one free pose, the goal)")
        .from(FieldSource::ReferenceCode, "TEB's min_samples");
    l.integer("max_poses", &BandConfig::max_poses, between(3, 1000)).means("most poses in the band")
        .from(FieldSource::Lookout);
    l.number("dt_min", &BandConfig::dt_min, positive()).unitIs("s")
        .means("lower bound of every interval in the solve");
    l.number("dt_max", &BandConfig::dt_max, positive()).unitIs("s")
        .means("upper bound of every interval in the solve: a longer one would let a human slip between two "
               "poses unseen by the human terms");
    l.number("reinit_distance", &BandConfig::reinit_distance, positive()).unitIs("m")
        .means("a local goal this far from the last band's end starts a fresh band");
    l.number("fresh_band_deviation", &BandConfig::fresh_band_deviation, positive()).unitIs("m")
        .means("a warm-started band farther than this from the global path is solved alongside a fresh band "
               "from the path, and the cheaper one kept")
        .from(FieldSource::Measured, "the corridor's planner failures");
    l.number("goal_tolerance", &BandConfig::goal_tolerance, positive()).unitIs("m")
        .means("this close to the goal the band planner stops the robot");
    l.relation("dt_hysteresis", "must be less than dt_ref",
               [](const BandConfig& c) { return c.dt_hysteresis < c.dt_ref; });
    l.relation("max_poses", "must be >= min_poses", [](const BandConfig& c) { return c.max_poses >= c.min_poses; });
    l.relation("dt_min", "must be less than dt_ref - dt_hysteresis",
               [](const BandConfig& c) { return c.dt_min < c.dt_ref - c.dt_hysteresis; });
    l.relation("dt_max", "must be >= dt_ref + dt_hysteresis",
               [](const BandConfig& c) { return c.dt_max >= c.dt_ref + c.dt_hysteresis; });
    return l;
  }();
  return list;
}

const FieldListOf<OptimizerConfig>& optimizerFields() {
  static const FieldListOf<OptimizerConfig> list = [] {
    FieldListOf<OptimizerConfig> l("The NLopt solve of the band.");
    l.choice("algorithm", &OptimizerConfig::algorithm, optimizerAlgorithmNames())
        .means("NLopt gradient algorithm (bench/RESULTS.md compares them)")
        .from(FieldSource::Measured, "bench/planner_teb_bench");
    l.integer("lbfgs_storage", &OptimizerConfig::lbfgs_storage, between(1, 1000))
        .means("L-BFGS vector storage (NLopt's set_vector_storage)");
    l.integer("outer_iterations", &OptimizerConfig::outer_iterations, between(1, 100))
        .means("outer iterations per cycle, each a resize of the band then a solve")
        .from(FieldSource::ReferenceCode, "TEB's no_outer_iterations");
    l.integer("max_evaluations", &OptimizerConfig::max_evaluations, between(1, 100000))
        .means("cost evaluations per solve, at most");
    l.number("ftol_rel", &OptimizerConfig::ftol_rel, nonNegative())
        .means("relative cost tolerance that ends a solve; 0 is NLopt's \"off\"");
    l.number("xtol_rel", &OptimizerConfig::xtol_rel, nonNegative())
        .means("relative step tolerance that ends a solve; 0 is NLopt's \"off\"");
    l.number("max_time_ms", &OptimizerConfig::max_time_ms, nonNegative()).unitIs("ms")
        .means("wall time per solve (NLopt's maxtime); 0 = no limit: a time limit makes runs depend on the "
               "machine");
    return l;
  }();
  return list;
}

const FieldListOf<ModeConfig>& modeFields() {
  static const FieldListOf<ModeConfig> list = [] {
    FieldListOf<ModeConfig> l("Pass Through and Approaching Goal (paper section III).");
    l.number("pass_through_speed", &ModeConfig::pass_through_speed, positive()).unitIs("m/s")
        .means("speed cap while passing through a passage")
        .from(FieldSource::Paper, "0.3; reference code 0.2");
    l.number("hold_time", &ModeConfig::hold_time, nonNegative()).unitIs("s")
        .means("Pass Through is held this long after the last passage detection")
        .from(FieldSource::ReferenceCode);
    l.number("approaching_goal_distance", &ModeConfig::approaching_goal_distance, nonNegative()).unitIs("m")
        .means("nearer the goal, the invisible-human cost is off").from(FieldSource::Paper);
    return l;
  }();
  return list;
}

const FieldListOf<FallbackConfig>& fallbackFields() {
  static const FieldListOf<FallbackConfig> list = [] {
    FieldListOf<FallbackConfig> l("What to do when a solve fails or gives a non-finite band.");
    l.number("max_age", &FallbackConfig::max_age, nonNegative()).unitIs("s")
        .means("the last good trajectory, shifted, is used this long after it was planned");
    l.integer("check_poses", &FallbackConfig::check_poses, between(0, 1000))
        .means("a solution whose first poses after the robot's overlap the static map is rejected")
        .from(FieldSource::ReferenceCode, "TEB's feasibility check");
    return l;
  }();
  return list;
}

template <class T>
void weightField(FieldListOf<T>& l, const std::string& meaning, FieldSource source = FieldSource::ReferenceCode) {
  l.number("weight", &T::weight, nonNegative()).means(meaning).from(source);
}

const FieldListOf<TimeTermConfig>& timeFields() {
  static const FieldListOf<TimeTermConfig> list = [] {
    FieldListOf<TimeTermConfig> l("The band's total time.");
    weightField(l, "per second of the band's total time");
    return l;
  }();
  return list;
}

const FieldListOf<VelocityTermConfig>& velocityFields() {
  static const FieldListOf<VelocityTermConfig> list = [] {
    FieldListOf<VelocityTermConfig> l("Speeds within the robot's limits.");
    weightField(l, "linear and angular alike");
    l.number("margin", &VelocityTermConfig::margin, nonNegative()).unitIs("m/s, rad/s")
        .means("the penalty starts this far below the limit");
    return l;
  }();
  return list;
}

const FieldListOf<AccelerationTermConfig>& accelerationFields() {
  static const FieldListOf<AccelerationTermConfig> list = [] {
    FieldListOf<AccelerationTermConfig> l("Accelerations within the robot's limits.");
    weightField(l, "linear and angular alike");
    l.number("margin", &AccelerationTermConfig::margin, nonNegative()).unitIs("m/s^2, rad/s^2")
        .means("the penalty starts this far below the limit");
    return l;
  }();
  return list;
}

const FieldListOf<KinematicsTermConfig>& kinematicsFields() {
  static const FieldListOf<KinematicsTermConfig> list = [] {
    FieldListOf<KinematicsTermConfig> l("Non-holonomic kinematics: consecutive poses on a common arc.");
    weightField(l, "the arc condition (TEB's weight_kinematics_nh)");
    l.number("forward_drive_weight", &KinematicsTermConfig::forward_drive_weight, nonNegative())
        .means("against driving backwards").from(FieldSource::ReferenceCode, "TEB's weight_kinematics_forward_drive");
    return l;
  }();
  return list;
}

// The static map's and the smb humans' clearance terms share their keys.
template <class T>
void clearanceFields(FieldListOf<T>& l, const std::string& what) {
  l.number("min_distance", &T::min_distance, nonNegative()).unitIs("m")
      .means("penalised below this distance, robot surface to " + what).from(FieldSource::ReferenceCode);
  weightField(l, "of the min_distance penalty");
  l.number("inflation_distance", &T::inflation_distance, nonNegative()).unitIs("m")
      .means("a weaker penalty up to this distance").from(FieldSource::ReferenceCode);
  l.number("inflation_weight", &T::inflation_weight, nonNegative()).means("of the inflation penalty")
      .from(FieldSource::ReferenceCode);
}

const FieldListOf<ObstacleTermConfig>& obstacleFields() {
  static const FieldListOf<ObstacleTermConfig> list = [] {
    FieldListOf<ObstacleTermConfig> l("Clearance from the static map (the distance field).");
    clearanceFields(l, "wall");
    return l;
  }();
  return list;
}

const FieldListOf<PathTermConfig>& pathFields() {
  static const FieldListOf<PathTermConfig> list = [] {
    FieldListOf<PathTermConfig> l("Closeness to the global path.");
    weightField(l, "per pose, on the squared distance from the global path", FieldSource::Lookout);
    return l;
  }();
  return list;
}

const FieldListOf<HumanObstacleTermConfig>& humanObstacleFields() {
  static const FieldListOf<HumanObstacleTermConfig> list = [] {
    FieldListOf<HumanObstacleTermConfig> l("Visible humans as plain obstacles at their current position (smb).");
    clearanceFields(l, "human disc");
    return l;
  }();
  return list;
}

const FieldListOf<HumanSafetyTermConfig>& humanSafetyFields() {
  static const FieldListOf<HumanSafetyTermConfig> list = [] {
    FieldListOf<HumanSafetyTermConfig> l("CoHAN: distance to each visible human's predicted pose.");
    l.number("min_distance", &HumanSafetyTermConfig::min_distance, nonNegative()).unitIs("m")
        .means("penalised below this distance, robot surface to human disc").from(FieldSource::Paper);
    weightField(l, "of the safety penalty");
    return l;
  }();
  return list;
}

const FieldListOf<TimeToCollisionTermConfig>& timeToCollisionFields() {
  static const FieldListOf<TimeToCollisionTermConfig> list = [] {
    FieldListOf<TimeToCollisionTermConfig> l("CoHAN: time to collision with each visible human.");
    l.number("threshold", &TimeToCollisionTermConfig::threshold, positive()).unitIs("s")
        .means("penalised below this time to collision").from(FieldSource::Paper);
    l.number("margin", &TimeToCollisionTermConfig::margin, nonNegative()).unitIs("m")
        .means("added to the sum of the radii");
    weightField(l, "of the time-to-collision penalty");
    return l;
  }();
  return list;
}

const FieldListOf<DirectionalTermConfig>& directionalFields() {
  static const FieldListOf<DirectionalTermConfig> list = [] {
    FieldListOf<DirectionalTermConfig> l(
        "CoHAN: (max((v_r - v_h) . d_rh / |d_rh|, 0) + |v_r| + 1) / |d_rh|, penalised above the threshold.");
    l.number("threshold", &DirectionalTermConfig::threshold, nonNegative()).unitIs("1/s")
        .means("penalised above this").from(FieldSource::ReferenceCode);
    weightField(l, "of the directional penalty");
    l.number("min_distance", &DirectionalTermConfig::min_distance, positive()).unitIs("m")
        .means("|d_rh| clamped from below");
    return l;
  }();
  return list;
}

const FieldListOf<VisibilityTermConfig>& visibilityFields() {
  static const FieldListOf<VisibilityTermConfig> list = [] {
    FieldListOf<VisibilityTermConfig> l("CoHAN: stay in a human's field of view when close.");
    l.angle("fov_deg", &VisibilityTermConfig::fov, sim::aboveUpTo(0.0, 360.0)).unitIs("deg")
        .means("the human's whole field of view");
    l.number("range", &VisibilityTermConfig::range, positive()).unitIs("m")
        .means("centre to centre: farther, no cost");
    weightField(l, "of the visibility penalty");
    l.number("min_speed", &VisibilityTermConfig::min_speed, nonNegative()).unitIs("m/s")
        .means("a slower human's facing is unknown: no cost");
    return l;
  }();
  return list;
}

const FieldListOf<InvisibleHumanTermConfig>& invisibleHumanFields() {
  static const FieldListOf<InvisibleHumanTermConfig> list = [] {
    FieldListOf<InvisibleHumanTermConfig> l("The invisible-human cost: the paper's equation (6), or Lookout's "
                                            "stopping form.");
    l.choice("formulation", &InvisibleHumanTermConfig::formulation, formulationNames())
        .means("paper: equation (6); stopping: V (reaction_time + v_n / braking) / d, which does not reward "
               "postponing");
    l.number("braking", &InvisibleHumanTermConfig::braking, positive()).unitIs("m/s^2")
        .means("stopping: the robot's assumed braking; not the base limit (0.3): with threshold 1 it acts "
               "within 2.5 m at 0.7 m/s")
        .from(FieldSource::Measured, "corridor.yaml");
    l.number("stopping_threshold", &InvisibleHumanTermConfig::stopping_threshold, nonNegative())
        .means("stopping: penalised above this ratio of distances").from(FieldSource::Measured, "corridor.yaml");
    l.number("human_speed", &InvisibleHumanTermConfig::human_speed, positive()).unitIs("m/s")
        .means("V, the hidden human's assumed speed").from(FieldSource::ReferenceCode, "1.5; paper 1.3");
    l.number("deceleration", &InvisibleHumanTermConfig::deceleration, nonNegative()).unitIs("m/s^2")
        .means("a, the hidden human's assumed deceleration")
        .from(FieldSource::ReferenceCode, "0.68; paper at most 2.94 (0.3 g)");
    l.number("reaction_time", &InvisibleHumanTermConfig::reaction_time, nonNegative()).unitIs("s")
        .means("within it the cost is V / d").from(FieldSource::Paper);
    l.number("threshold", &InvisibleHumanTermConfig::threshold, nonNegative())
        .means("paper: penalised above this").from(FieldSource::ReferenceCode);
    weightField(l, "of the invisible-human penalty");
    l.number("min_distance", &InvisibleHumanTermConfig::min_distance, positive()).unitIs("m")
        .means("d clamped from below");
    return l;
  }();
  return list;
}

}  // namespace

const sim::NameTable<InvisibleHumanFormulation>& formulationNames() {
  static const sim::NameTable<InvisibleHumanFormulation> table = {
      {InvisibleHumanFormulation::Paper, "paper"}, {InvisibleHumanFormulation::Stopping, "stopping"}};
  return table;
}

const sim::FieldListOf<TebConfig>& tebConfigFields() {
  static const FieldListOf<TebConfig> list = [] {
    FieldListOf<TebConfig> l("The timed-elastic-band planner of the smb, cohan and cohan-invisible profiles. The "
                             "robot's limits come from robot.limits.");
    l.block("band", &TebConfig::band, bandFields());
    l.block("optimizer", &TebConfig::optimizer, optimizerFields());
    l.block("modes", &TebConfig::modes, modeFields());
    l.block("fallback", &TebConfig::fallback, fallbackFields());
    l.block("time", &TebConfig::time, timeFields());
    l.block("velocity", &TebConfig::velocity, velocityFields());
    l.block("acceleration", &TebConfig::acceleration, accelerationFields());
    l.block("kinematics", &TebConfig::kinematics, kinematicsFields());
    l.block("obstacle", &TebConfig::obstacle, obstacleFields());
    l.block("path", &TebConfig::path, pathFields());
    l.block("human_obstacle", &TebConfig::human_obstacle, humanObstacleFields());
    l.block("human_safety", &TebConfig::human_safety, humanSafetyFields());
    l.block("time_to_collision", &TebConfig::time_to_collision, timeToCollisionFields());
    l.block("directional", &TebConfig::directional, directionalFields());
    l.block("visibility", &TebConfig::visibility, visibilityFields());
    l.block("invisible_human", &TebConfig::invisible_human, invisibleHumanFields());
    return l;
  }();
  return list;
}

void validateTebConfig(const TebConfig& config) {
  if (!(std::isfinite(config.control_period) && config.control_period > 0.0)) {
    throw sim::ConfigError("control_period", "must be greater than 0");
  }
  sim::checkFields(tebConfigFields(), config);
}

}  // namespace lookout::planner
