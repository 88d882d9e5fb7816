// One control cycle of the band planner.

#include "lookout/planner/band/teb_planner.hpp"

#include <algorithm>
#include <cmath>

#include "lookout/planner/band/cost_term_registry.hpp"
#include "lookout/planner/band/local_goal.hpp"
#include "lookout/planner/chord_clearance.hpp"
#include "lookout/planner/people_gap.hpp"
#include "lookout/planner/polyline.hpp"
#include "lookout/planner/rollout.hpp"
#include "lookout/planner/band/segment_velocity.hpp"

namespace lookout::planner {

namespace {

bool finitePose(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

// The summed cost of the terms about people (every term beyond the band's own).
double peopleCost(const std::vector<TermCost>& costs) {
  double sum = 0.0;
  for (const TermCost& term : costs) {
    for (const CostTermEntry& entry : costTermRegistry()) {
      if (entry.name == term.name && entry.needs != Knowledge::Band) sum += term.cost;
    }
  }
  return sum;
}

bool usablePath(const std::vector<Vec2>* path) {
  return path != nullptr && !path->empty() &&
         std::all_of(path->begin(), path->end(), [](const Vec2& p) { return p.allFinite(); });
}

// The farthest any pose of the band lies from the path.
double maxPathDeviation(const Band& band, const std::vector<Vec2>& path) {
  double farthest = 0.0;
  for (const Pose2& p : band.poses) farthest = std::max(farthest, projectOntoPath(path, p.position()).distance);
  return farthest;
}

TebConfig validated(const TebConfig& config) {
  validateTebConfig(config);
  return config;
}

sim::RobotDescription validated(const sim::RobotDescription& robot) {
  sim::checkRobotDescription(robot);
  return robot;
}

}  // namespace

TebPlanner::TebPlanner(const TebConfig& config, const TebProfile& profile, const sim::RobotDescription& robot)
    : TebPlanner(config, profile, robot, makeCostTerms(config, profile)) {}

TebPlanner::TebPlanner(const TebConfig& config, const TebProfile& profile, const sim::RobotDescription& robot,
                       CostTerms terms)
    : config_(validated(config)),
      profile_(profile),
      robot_(validated(robot)),
      optimizer_(config.optimizer, std::move(terms)),
      modes_(config.modes),
      patience_(config.patience),
      pull_over_(config.pull_over) {}

LocalPlannerOutput TebPlanner::plan(const LocalPlannerInput& input) {
  const Pose2& pose = input.robot.pose;
  const Twist twist{std::isfinite(input.robot.twist.v) ? input.robot.twist.v : 0.0,
                    std::isfinite(input.robot.twist.w) ? input.robot.twist.w : 0.0};
  const Vec2 goal = input.goal.position().allFinite()
                        ? input.goal.position()
                        : (usablePath(input.global_path) ? input.global_path->back() : pose.position());
  const double to_goal = (goal - pose.position()).norm();

  // The mode, from the passage detector and the distance to the goal.
  PlannerMode mode = PlannerMode::Normal;
  if (profile_.modes) mode = modes_.update(input.time, input.passage, input.invisible_humans, to_goal);

  if (!finitePose(pose) || !usablePath(input.global_path)) return fallback(input, twist, mode);
  if (to_goal <= config_.band.goal_tolerance) {
    // Arrived: stop and forget the band.
    band_ = {};
    LocalPlannerOutput out = safeStop(pose, Twist{}, robot_.limits, config_.control_period);
    out.mode = mode;
    return out;
  }

  // The scene: limits in force, the robot, the map, the humans.
  PlanningScene scene;
  scene.robot_radius = robot_.radius;
  scene.start_twist = twist;
  scene.limits = limitsInMode(mode, robot_.limits, config_.modes, modes_.passageDistance(pose.position()));
  const sim::DiffDriveLimits& limits = scene.limits;
  scene.field = input.field;
  walls_.rebind(input.field);
  if (input.field != nullptr) scene.walls = &walls_;
  // Patience (patience.hpp): held without progress, back away from the
  // person who holds the robot, then (the human-aware profiles) plan people's
  // discs smaller.
  const PatienceStep wait = patience_.update(input.time, remainingAlong(*input.global_path, pose.position()));
  relief_ = profile_.knows(Knowledge::HumanAware) ? wait.relief : 0.0;
  if (wait.retreat) {
    if (std::optional<LocalPlannerOutput> back = retreat(input)) {
      back->mode = mode;
      return *back;
    }
  }
  for (const PlannedHuman& human : input.humans) {
    if (human.position.allFinite() && human.velocity.allFinite() && std::isfinite(human.radius)) {
      PlannedHuman planned = human;
      planned.radius -= relief_;  // 0 without a wait: the radius unchanged
      scene.humans.emplace_back(planned);
    }
  }
  for (const InvisibleHuman& human : input.invisible_humans) {
    if (human.position.allFinite() && std::isfinite(human.radius)) scene.invisible_humans.push_back(human);
  }
  scene.invisible_humans_active =
      mode == PlannerMode::Normal ||
      (mode == PlannerMode::PassThrough && config_.modes.invisible_cost_in_pass_through);

  // The band: the local goal, the last solution moved to the new start (or a fresh one), resized.
  LocalGoal local = localGoal(*input.global_path, pose.position(), config_.band.lookahead);
  if (profile_.knows(Knowledge::HumanAware) && input.field != nullptr && config_.keep_right.shift > 0.0) {
    local.path = keptRight(local.path, *input.field, robot_.radius, local.is_path_end, config_.keep_right);
    local.goal = local.path.back();
  }
  scene.local_path = local.path;
  scene.end_at_rest = local.is_path_end;
  const BandMotion motion{limits.max_forward, limits.max_turn, limits.max_linear_accel, twist.v,
                          scene.end_at_rest};
  cycle_evaluations_ = 0;
  const bool warm = warmStartBand(band_, pose, local.goal, config_.band);
  if (!warm) band_ = initialBand(pose, local.path, local.goal, config_.band, motion);
  bool solved = solve(scene, band_, last_result_, config_.optimizer.outer_iterations);

  // A warm band that strayed from the path may sit in a poor local minimum
  // (around an obstacle on the wrong side), and so may one stuck creeping
  // (fresh_band_slowness): a fresh band from the path is solved too, with
  // one outer iteration to bound the cycle's time, and the cheaper of the
  // two kept; for a creeping band only if the fresh one is no worse for the
  // people, whom its slowness may be what keeps clear.
  const double slowness = config_.band.fresh_band_slowness;
  const bool slow = slowness > 0.0 && solved && limits.max_forward > 0.0 &&
                    band_.duration() * limits.max_forward > slowness * polylineLength(local.path);
  const bool strayed = warm && maxPathDeviation(band_, local.path) > config_.band.fresh_band_deviation;
  if (warm && (slow || strayed)) {
    Band fresh = initialBand(pose, local.path, local.goal, config_.band, motion);
    OptimizerResult fresh_result;
    if (solve(scene, fresh, fresh_result, 1) && (!solved || fresh_result.cost < last_result_.cost) &&
        (strayed || peopleCost(fresh_result.costs) <= peopleCost(last_result_.costs))) {
      band_ = std::move(fresh);
      last_result_ = std::move(fresh_result);
      solved = true;
    }
  }
  if (!solved || !band_.finite() || !feasible(input.field)) {
    band_ = {};
    return fallback(input, twist, mode);
  }

  // The command: the first interval's twist, within the limits in force.
  const SegmentVelocity first = segmentVelocity(band_, 0);
  LocalPlannerOutput out;
  out.command.v = std::clamp(first.v, -limits.max_backward, limits.max_forward);
  out.command.w = std::clamp(first.w, -limits.max_turn, limits.max_turn);
  if (config_.fallback.admissible_speed && input.field != nullptr) {
    out.command.v = admissibleSpeed(pose, out.command, robot_.limits, config_.control_period, *input.field,
                                    robot_.radius + config_.fallback.wall_margin);
  }
  if (config_.fallback.people_margin > 0.0) {
    out.command.v = peopleAdmissibleSpeed(pose, twist, out.command, robot_.limits, config_.control_period,
                                          robot_.radius, input.humans, config_.fallback.people_prediction,
                                          config_.fallback.people_margin);
  }
  out.trajectory = band_.trajectory();
  out.ok = true;
  out.mode = mode;
  out.costs = last_result_.costs;
  // Pulling over (band_pull_over.hpp): backing aside instead of straight;
  // not once patience has begun to relieve a wait (it is the way out of a
  // freeze, and pulling over backs the robot off the progress it counts).
  if (wait.relief > 0.0) {
    pull_over_.cancel();
  } else if (std::optional<Twist> aside = pull_over_.update(input, out.command, robot_,
                                                            robot_.radius + config_.fallback.wall_margin,
                                                            config_.control_period)) {
    out.command = *aside;
    out.trajectory = rolloutTwist(pose, out.command, 1.0, 0.1);
  }

  StoredPlan stored;
  stored.time = input.time;
  stored.trajectory = out.trajectory;
  for (int k = 0; k + 1 < band_.size(); ++k) {
    const SegmentVelocity s = segmentVelocity(band_, k);
    stored.twists.push_back({std::clamp(s.v, -limits.max_backward, limits.max_forward),
                             std::clamp(s.w, -limits.max_turn, limits.max_turn)});
  }
  last_good_ = std::move(stored);
  return out;
}

std::optional<LocalPlannerOutput> TebPlanner::retreat(const LocalPlannerInput& input) const {
  const Pose2& pose = input.robot.pose;
  const Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
  bool held = false;
  for (const PlannedHuman& human : input.humans) {
    if (!human.position.allFinite()) continue;
    const Vec2 offset = human.position - pose.position();
    const double distance = offset.norm();
    if (offset.dot(heading) < 0.0 && distance < config_.patience.retreat_near + robot_.radius) return std::nullopt;
    held = held || distance <= config_.patience.retreat_near;
  }
  if (!held) return std::nullopt;
  const Twist command{-std::min(config_.patience.retreat_speed, robot_.limits.max_backward), 0.0};
  if (input.field != nullptr) {
    // The whole way back (the backing away and braking from it) must keep
    // the radius and the wall margin: slowing down near a wall instead would
    // creep the robot into it (the soak found one, room_exit seed 1001).
    const double speed = -command.v;
    const double reach = speed * config_.patience.retreat_time +
                         speed * speed / (2.0 * robot_.limits.max_linear_accel);
    if (!chordKeepsClearance(*input.field, pose.position(), pose.position() - heading * reach,
                             robot_.radius + config_.fallback.wall_margin)) {
      return std::nullopt;
    }
  }
  LocalPlannerOutput out;
  out.command = command;
  out.ok = true;
  // A second of the backing away, as the plan.
  out.trajectory = rolloutTwist(pose, command, 1.0, 0.1);
  return out;
}

bool TebPlanner::solve(const PlanningScene& scene, Band& band, OptimizerResult& result, int outer) {
  // Outer iterations: resize, then a bounded solve.
  for (int i = 0; i < outer; ++i) {
    resizeBand(band, config_.band);
    result = optimizer_.optimize(scene, config_.band.dt_min, config_.band.dt_max, band);
    cycle_evaluations_ += result.evaluations;
    if (!result.ok) return false;
  }
  return true;
}

bool TebPlanner::feasible(const sim::DistanceField* field) const {
  if (field == nullptr) return true;
  const int last = std::min(band_.size() - 1, config_.fallback.check_poses);
  for (int k = 1; k <= last; ++k) {
    if (field->clearance(band_.poses[k].position()) + 1e-3 < robot_.radius) return false;
  }
  return true;
}

LocalPlannerOutput TebPlanner::fallback(const LocalPlannerInput& input, const Twist& twist,
                                        PlannerMode mode) {
  LocalPlannerOutput out;
  std::optional<LocalPlannerOutput> shifted;
  if (last_good_ && input.time - last_good_->time <= config_.fallback.max_age) {
    shifted = shiftedPlan(*last_good_, input.time - last_good_->time);
  }
  if (shifted && input.field != nullptr &&
      !commandKeepsClear(input.robot.pose, shifted->command, robot_.limits, config_.control_period, *input.field,
                         robot_.radius + config_.fallback.wall_margin)) {
    shifted.reset();  // the replay would steer into a wall: brake instead
  }
  if (shifted) {
    out = *shifted;
  } else {
    out = safeStop(input.robot.pose, twist, robot_.limits, config_.control_period);
  }
  out.ok = false;
  out.mode = mode;
  return out;
}

}  // namespace lookout::planner
