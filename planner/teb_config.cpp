// Checks of the band planner's parameters.

#include "planner/teb_config.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace lookout::planner {

namespace {

void require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw TebConfigError(field, rule);
}

void positive(double value, const std::string& field) {
  require(std::isfinite(value) && value > 0.0, field, "must be a finite number > 0");
}

void nonNegative(double value, const std::string& field) {
  require(std::isfinite(value) && value >= 0.0, field, "must be a finite number >= 0");
}

}  // namespace

void validateTebConfig(const TebConfig& c) {
  positive(c.limits.max_forward, "limits.max_forward");
  positive(c.limits.max_backward, "limits.max_backward");
  positive(c.limits.max_turn, "limits.max_turn");
  positive(c.limits.max_linear_accel, "limits.max_linear_accel");
  positive(c.limits.max_angular_accel, "limits.max_angular_accel");
  positive(c.control_period, "control_period");

  positive(c.band.lookahead, "band.lookahead");
  positive(c.band.dt_ref, "band.dt_ref");
  nonNegative(c.band.dt_hysteresis, "band.dt_hysteresis");
  require(c.band.dt_hysteresis < c.band.dt_ref, "band.dt_hysteresis", "must be less than dt_ref");
  require(c.band.min_poses >= 3, "band.min_poses", "must be >= 3");
  require(c.band.max_poses >= c.band.min_poses, "band.max_poses", "must be >= min_poses");
  positive(c.band.dt_min, "band.dt_min");
  require(c.band.dt_min < c.band.dt_ref - c.band.dt_hysteresis, "band.dt_min",
          "must be less than dt_ref - dt_hysteresis");
  require(std::isfinite(c.band.dt_max) && c.band.dt_max >= c.band.dt_ref + c.band.dt_hysteresis,
          "band.dt_max", "must be >= dt_ref + dt_hysteresis");
  positive(c.band.reinit_distance, "band.reinit_distance");
  positive(c.band.fresh_band_deviation, "band.fresh_band_deviation");
  nonNegative(c.band.goal_tolerance, "band.goal_tolerance");

  const std::vector<std::string>& algorithms = optimizerAlgorithmNames();
  if (std::find(algorithms.begin(), algorithms.end(), c.optimizer.algorithm) == algorithms.end()) {
    std::string known;
    for (const std::string& name : algorithms) known += (known.empty() ? "" : ", ") + name;
    require(false, "optimizer.algorithm", "unknown '" + c.optimizer.algorithm + "' (known: " + known + ")");
  }
  require(c.optimizer.lbfgs_storage >= 1, "optimizer.lbfgs_storage", "must be >= 1");
  require(c.optimizer.outer_iterations >= 1, "optimizer.outer_iterations", "must be >= 1");
  require(c.optimizer.max_evaluations >= 1, "optimizer.max_evaluations", "must be >= 1");
  nonNegative(c.optimizer.ftol_rel, "optimizer.ftol_rel");
  nonNegative(c.optimizer.xtol_rel, "optimizer.xtol_rel");
  nonNegative(c.optimizer.max_time_ms, "optimizer.max_time_ms");

  positive(c.modes.pass_through_speed, "modes.pass_through_speed");
  nonNegative(c.modes.hold_time, "modes.hold_time");
  nonNegative(c.modes.approaching_goal_distance, "modes.approaching_goal_distance");
  nonNegative(c.fallback.max_age, "fallback.max_age");
  require(c.fallback.check_poses >= 0, "fallback.check_poses", "must be >= 0");

  nonNegative(c.time.weight, "time.weight");
  nonNegative(c.velocity.weight, "velocity.weight");
  nonNegative(c.velocity.margin, "velocity.margin");
  nonNegative(c.acceleration.weight, "acceleration.weight");
  nonNegative(c.acceleration.margin, "acceleration.margin");
  nonNegative(c.kinematics.weight, "kinematics.weight");
  nonNegative(c.kinematics.forward_drive_weight, "kinematics.forward_drive_weight");
  nonNegative(c.obstacle.min_distance, "obstacle.min_distance");
  nonNegative(c.obstacle.weight, "obstacle.weight");
  nonNegative(c.obstacle.inflation_distance, "obstacle.inflation_distance");
  nonNegative(c.obstacle.inflation_weight, "obstacle.inflation_weight");
  nonNegative(c.path.weight, "path.weight");
  nonNegative(c.human_obstacle.min_distance, "human_obstacle.min_distance");
  nonNegative(c.human_obstacle.weight, "human_obstacle.weight");
  nonNegative(c.human_obstacle.inflation_distance, "human_obstacle.inflation_distance");
  nonNegative(c.human_obstacle.inflation_weight, "human_obstacle.inflation_weight");
  nonNegative(c.human_safety.min_distance, "human_safety.min_distance");
  nonNegative(c.human_safety.weight, "human_safety.weight");
  positive(c.time_to_collision.threshold, "time_to_collision.threshold");
  nonNegative(c.time_to_collision.margin, "time_to_collision.margin");
  nonNegative(c.time_to_collision.weight, "time_to_collision.weight");
  nonNegative(c.directional.threshold, "directional.threshold");
  nonNegative(c.directional.weight, "directional.weight");
  positive(c.directional.min_distance, "directional.min_distance");
  require(std::isfinite(c.visibility.fov) && c.visibility.fov > 0.0 && c.visibility.fov <= 2.0 * sim::kPi,
          "visibility.fov", "must be in (0, 2 pi]");
  positive(c.visibility.range, "visibility.range");
  nonNegative(c.visibility.weight, "visibility.weight");
  nonNegative(c.visibility.min_speed, "visibility.min_speed");
  nonNegative(c.invisible_human.human_speed, "invisible_human.human_speed");
  nonNegative(c.invisible_human.deceleration, "invisible_human.deceleration");
  nonNegative(c.invisible_human.reaction_time, "invisible_human.reaction_time");
  nonNegative(c.invisible_human.threshold, "invisible_human.threshold");
  nonNegative(c.invisible_human.weight, "invisible_human.weight");
  positive(c.invisible_human.min_distance, "invisible_human.min_distance");
  positive(c.invisible_human.braking, "invisible_human.braking");
  nonNegative(c.invisible_human.stopping_threshold, "invisible_human.stopping_threshold");
}

const char* formulationName(InvisibleHumanFormulation formulation) {
  switch (formulation) {
    case InvisibleHumanFormulation::Paper: return "paper";
    case InvisibleHumanFormulation::Stopping: return "stopping";
  }
  return "paper";
}

std::optional<InvisibleHumanFormulation> formulationFromName(const std::string& name) {
  for (auto f : {InvisibleHumanFormulation::Paper, InvisibleHumanFormulation::Stopping}) {
    if (name == formulationName(f)) return f;
  }
  return std::nullopt;
}

}  // namespace lookout::planner
