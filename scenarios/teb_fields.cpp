// The `planner.teb:` block: the human-aware optimizer shared by the smb,
// cohan and cohan-invisible profiles (planner/teb_config.hpp), one sub-block
// per part and per cost term. The robot's limits come from `robot.limits`.

#include "scenarios/scenario_fields.hpp"

namespace lookout::scenarios {

namespace {

// Reads sub-block `key` of `parent` with `fill`, when present.
template <class Fill>
void block(FieldReader& parent, const std::string& key, const std::string& file, Fill fill) {
  if (!parent.has(key)) return;
  FieldReader f(parent.node(key), file, parent.keyPath(key));
  fill(f);
  f.finish();
}

template <class Term>
void weightOnly(FieldReader& parent, const std::string& key, const std::string& file, Term& term) {
  block(parent, key, file, [&](FieldReader& f) { f.nonNegative("weight", term.weight); });
}

template <class Term>
void obstacleLike(FieldReader& parent, const std::string& key, const std::string& file, Term& t) {
  block(parent, key, file, [&](FieldReader& f) {
    f.nonNegative("min_distance", t.min_distance);
    f.nonNegative("weight", t.weight);
    f.nonNegative("inflation_distance", t.inflation_distance);
    f.nonNegative("inflation_weight", t.inflation_weight);
  });
}

}  // namespace

void readTeb(FieldReader& planner_block, const std::string& file, planner::TebConfig& c) {
  block(planner_block, "teb", file, [&](FieldReader& teb) {
    block(teb, "band", file, [&](FieldReader& f) {
      f.positive("lookahead", c.band.lookahead);
      f.positive("dt_ref", c.band.dt_ref);
      f.nonNegative("dt_hysteresis", c.band.dt_hysteresis);
      f.integer("min_poses", c.band.min_poses, 2, 1000);
      f.integer("max_poses", c.band.max_poses, 2, 1000);
      f.positive("dt_min", c.band.dt_min);
      f.positive("dt_max", c.band.dt_max);
      f.positive("reinit_distance", c.band.reinit_distance);
      f.positive("fresh_band_deviation", c.band.fresh_band_deviation);
      f.positive("goal_tolerance", c.band.goal_tolerance);
    });
    block(teb, "optimizer", file, [&](FieldReader& f) {
      f.text("algorithm", c.optimizer.algorithm);
      f.integer("lbfgs_storage", c.optimizer.lbfgs_storage, 1, 1000);
      f.integer("outer_iterations", c.optimizer.outer_iterations, 1, 100);
      f.integer("max_evaluations", c.optimizer.max_evaluations, 1, 100000);
      f.positive("ftol_rel", c.optimizer.ftol_rel);
      f.positive("xtol_rel", c.optimizer.xtol_rel);
      f.nonNegative("max_time_ms", c.optimizer.max_time_ms);
    });
    block(teb, "modes", file, [&](FieldReader& f) {
      f.positive("pass_through_speed", c.modes.pass_through_speed);
      f.nonNegative("hold_time", c.modes.hold_time);
      f.nonNegative("approaching_goal_distance", c.modes.approaching_goal_distance);
    });
    block(teb, "fallback", file, [&](FieldReader& f) {
      f.nonNegative("max_age", c.fallback.max_age);
      f.integer("check_poses", c.fallback.check_poses, 0, 1000);
    });
    weightOnly(teb, "time", file, c.time);
    block(teb, "velocity", file, [&](FieldReader& f) {
      f.nonNegative("weight", c.velocity.weight);
      f.nonNegative("margin", c.velocity.margin);
    });
    block(teb, "acceleration", file, [&](FieldReader& f) {
      f.nonNegative("weight", c.acceleration.weight);
      f.nonNegative("margin", c.acceleration.margin);
    });
    block(teb, "kinematics", file, [&](FieldReader& f) {
      f.nonNegative("weight", c.kinematics.weight);
      f.nonNegative("forward_drive_weight", c.kinematics.forward_drive_weight);
    });
    obstacleLike(teb, "obstacle", file, c.obstacle);
    weightOnly(teb, "path", file, c.path);
    obstacleLike(teb, "human_obstacle", file, c.human_obstacle);
    block(teb, "human_safety", file, [&](FieldReader& f) {
      f.nonNegative("min_distance", c.human_safety.min_distance);
      f.nonNegative("weight", c.human_safety.weight);
    });
    block(teb, "time_to_collision", file, [&](FieldReader& f) {
      f.positive("threshold", c.time_to_collision.threshold);
      f.nonNegative("margin", c.time_to_collision.margin);
      f.nonNegative("weight", c.time_to_collision.weight);
    });
    block(teb, "directional", file, [&](FieldReader& f) {
      f.nonNegative("threshold", c.directional.threshold);
      f.nonNegative("weight", c.directional.weight);
      f.positive("min_distance", c.directional.min_distance);
    });
    block(teb, "visibility", file, [&](FieldReader& f) {
      f.angleDegrees("fov_deg", c.visibility.fov, 1.0, 360.0);
      f.positive("range", c.visibility.range);
      f.nonNegative("weight", c.visibility.weight);
      f.nonNegative("min_speed", c.visibility.min_speed);
    });
    block(teb, "invisible_human", file, [&](FieldReader& f) {
      f.positive("human_speed", c.invisible_human.human_speed);
      f.nonNegative("deceleration", c.invisible_human.deceleration);
      f.nonNegative("reaction_time", c.invisible_human.reaction_time);
      f.nonNegative("threshold", c.invisible_human.threshold);
      f.nonNegative("weight", c.invisible_human.weight);
      f.positive("min_distance", c.invisible_human.min_distance);
      std::string formulation = planner::formulationName(c.invisible_human.formulation);
      f.choice("formulation", formulation, {"paper", "stopping"});
      c.invisible_human.formulation = *planner::formulationFromName(formulation);
      f.positive("braking", c.invisible_human.braking);
      f.nonNegative("stopping_threshold", c.invisible_human.stopping_threshold);
    });
  });
}

}  // namespace lookout::scenarios
