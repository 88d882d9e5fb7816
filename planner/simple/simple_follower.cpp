// Pure pursuit with turn-in-place, goal slow-down and a stop for humans ahead.

#include "lookout/planner/simple/simple_follower.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "lookout/planner/polyline.hpp"
#include "lookout/planner/simple/rollout.hpp"
#include "lookout/sim/field_checks.hpp"

namespace lookout::planner {

namespace {

bool finitePose(const Pose2& pose) {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
}

bool finitePath(const std::vector<Vec2>& path) {
  return std::all_of(path.begin(), path.end(), [](const Vec2& p) { return p.allFinite(); });
}

// True when the straight chord from a to b keeps at least `clearance` from the
// walls (sampled every 2.5 cm, the field giving the exact distance at each).
bool chordClear(const sim::DistanceField& field, const Vec2& a, const Vec2& b, double clearance) {
  const double length = (b - a).norm();
  const int samples = std::max(1, static_cast<int>(std::ceil(length / 0.025)));
  for (int i = 0; i <= samples; ++i) {
    if (field.clearance(a + (b - a) * (static_cast<double>(i) / samples)) < clearance) return false;
  }
  return true;
}

}  // namespace

const sim::FieldListOf<SimpleFollowerConfig>& simpleFollowerFields() {
  using sim::FieldSource;
  using sim::aboveUpTo;
  using sim::between;
  using C = SimpleFollowerConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("The simple profile: pure pursuit with turn-in-place, a goal slow-down and a stop for "
                          "humans ahead. Its speed limits come from robot.limits.");
    l.number("lookahead", &C::lookahead, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("the carrot's distance along the path from the robot's projection onto it");
    l.number("min_lookahead", &C::min_lookahead, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("the lookahead halves down to this while the chord to the carrot passes closer than the radius "
               "plus clearance_margin to a wall (pure pursuit cuts corners by up to lookahead / 3)");
    l.number("clearance_margin", &C::clearance_margin, between(0.0, 10.0)).unitIs("m")
        .means("added to the robot's radius for the chord's clearance");
    l.angle("turn_in_place_angle_deg", &C::turn_in_place_angle, sim::aboveUpTo(0.0, 180.0)).unitIs("deg")
        .means("a carrot further off the heading turns the robot in place");
    l.number("turn_gain", &C::turn_gain, aboveUpTo(0.0, 100.0)).unitIs("1/s")
        .means("rad/s of turn per rad of heading error, turning in place");
    l.number("goal_tolerance", &C::goal_tolerance, aboveUpTo(0.0, 10.0)).unitIs("m")
        .means("this close to the path's end the robot stops");
    l.number("goal_decel", &C::goal_decel, aboveUpTo(0.0, 20.0)).unitIs("m/s^2")
        .means("speed at most sqrt(2 goal_decel distance-to-goal)");
    l.number("slow_distance", &C::slow_distance, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("a human nearer ahead, surface to surface, slows the robot");
    l.number("stop_distance", &C::stop_distance, between(0.0, 100.0)).unitIs("m")
        .means("a human nearer ahead, surface to surface, stops the robot");
    l.number("corridor_margin", &C::corridor_margin, between(0.0, 10.0)).unitIs("m")
        .means("added to the robot's radius on each side of the path: a human inside is ahead");
    l.number("yield_after", &C::yield_after, between(0.0, 3600.0)).unitIs("s")
        .means("held at a stop by a human ahead this long, the robot backs away (0: never, the robot waits)");
    l.number("yield_speed", &C::yield_speed, aboveUpTo(0.0, 10.0)).unitIs("m/s")
        .means("backing away, at most robot.limits.max_backward");
    l.number("yield_time", &C::yield_time, aboveUpTo(0.0, 60.0)).unitIs("s")
        .means("how long each backing away lasts; then the robot waits yield_after again");
    l.number("plan_horizon", &C::plan_horizon, aboveUpTo(0.0, 60.0)).unitIs("s").means("length of the reported trajectory");
    l.number("plan_dt", &C::plan_dt, between(0.001, 10.0)).unitIs("s").means("time between the reported trajectory's poses");
    l.relation("plan_horizon", "must be at most 1000 plan_dt steps",
               [](const C& c) { return c.plan_horizon / c.plan_dt <= 1000.0; });
    l.relation("min_lookahead", "must not exceed lookahead", [](const C& c) { return c.min_lookahead <= c.lookahead; });
    l.relation("stop_distance", "must be less than slow_distance",
               [](const C& c) { return c.stop_distance < c.slow_distance; });
    return l;
  }();
  return list;
}

SimpleFollower::SimpleFollower(const SimpleFollowerConfig& config, const sim::RobotDescription& robot)
    : config_(config), robot_(robot) {
  sim::checkFields(simpleFollowerFields(), config);
  sim::checkRobotDescription(robot);
}

double humanSpeedScale(const Pose2& pose, double robot_radius, const std::vector<PlannedHuman>& humans,
                       const SimpleFollowerConfig& config) {
  const Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
  const Vec2 left(-heading.y(), heading.x());
  double scale = 1.0;
  for (const PlannedHuman& human : humans) {
    if (!human.position.allFinite() || !std::isfinite(human.radius)) continue;
    // In the corridor: ahead of the robot's centre, the disc overlapping its width plus margin.
    const Vec2 offset = human.position - pose.position();
    const double half_width = robot_radius + config.corridor_margin + human.radius;
    if (offset.dot(heading) <= 0.0 || std::abs(offset.dot(left)) >= half_width) continue;
    const double gap = offset.norm() - robot_radius - human.radius;
    const double factor =
        (gap - config.stop_distance) / (config.slow_distance - config.stop_distance);
    scale = std::min(scale, std::clamp(factor, 0.0, 1.0));
  }
  return scale;
}

Twist SimpleFollower::yieldCommand(const LocalPlannerInput& input) const {
  const Pose2& pose = input.robot.pose;
  const double speed = std::min(config_.yield_speed, robot_.limits.max_backward);
  // The way behind: the chord to where a plan_horizon of backing would end.
  const Vec2 behind = pose.position() - speed * config_.plan_horizon * Vec2(std::cos(pose.yaw), std::sin(pose.yaw));
  if (input.field != nullptr &&
      !chordClear(*input.field, pose.position(), behind, robot_.radius + config_.clearance_margin)) {
    return Twist{};
  }
  return Twist{-speed, 0.0};
}

LocalPlannerOutput SimpleFollower::plan(const LocalPlannerInput& input) {
  const Pose2& pose = input.robot.pose;
  LocalPlannerOutput out;
  out.mode = PlannerMode::Normal;
  // A stop: standing still for the whole horizon (no poses if the pose itself is bad).
  auto stop = [&](bool ok) {
    out.command = Twist{};
    out.ok = ok;
    out.trajectory = rolloutTwist(pose, out.command, config_.plan_horizon, config_.plan_dt);
    return out;
  };
  if (!finitePose(pose)) return stop(false);
  if (input.global_path == nullptr || input.global_path->empty() ||
      !finitePath(*input.global_path)) {
    return stop(false);
  }
  const std::vector<Vec2>& path = *input.global_path;

  // Arrived: within the tolerance of the path's end.
  const Vec2 robot = pose.position();
  const double to_end = (path.back() - robot).norm();
  if (to_end <= config_.goal_tolerance) return stop(true);

  // The carrot: lookahead metres on from the robot's projection onto the path.
  const PathProjection projection = projectOntoPath(path, robot);
  const double remaining = std::max(to_end, polylineLength(path) - projection.arc_length);
  double lookahead = config_.lookahead;
  Vec2 carrot = pointAtArcLength(path, projection.arc_length + lookahead);
  if (input.field != nullptr) {
    const double clearance = robot_.radius + config_.clearance_margin;
    while (lookahead > config_.min_lookahead && !chordClear(*input.field, robot, carrot, clearance)) {
      lookahead = std::max(config_.min_lookahead, 0.5 * lookahead);
      carrot = pointAtArcLength(path, projection.arc_length + lookahead);
    }
  }
  const Vec2 to_carrot = carrot - robot;
  const double carrot_distance = to_carrot.norm();
  if (!(carrot_distance > 1e-9)) return stop(true);
  const double heading_error = sim::wrapAngle(std::atan2(to_carrot.y(), to_carrot.x()) - pose.yaw);

  // Turn no faster than the base can stop at the carrot's bearing: a
  // slow-turning base would otherwise overshoot and weave.
  const sim::DiffDriveLimits& limits = robot_.limits;
  const double stoppable = std::sqrt(2.0 * limits.max_angular_accel * std::abs(heading_error));
  const double max_turn = std::min(limits.max_turn, stoppable);

  Twist command;
  if (std::abs(heading_error) > config_.turn_in_place_angle) {
    // Far off the heading: turn on the spot.
    command.w = std::clamp(config_.turn_gain * heading_error, -max_turn, max_turn);
  } else {
    // Speed: the limit, the goal ramp, the humans ahead; then the arc through the carrot.
    double v = std::min(limits.max_forward, std::sqrt(2.0 * config_.goal_decel * remaining));
    const double scale = humanSpeedScale(pose, robot_.radius, input.humans, config_);
    // Giving way (see the header): held at a stop long enough, back away for
    // yield_time whatever the gap does meanwhile, then wait again.
    const bool yielding = yield_until_ >= 0.0 && input.time < yield_until_;
    if (config_.yield_after <= 0.0 || (scale > 0.0 && !yielding)) {
      held_since_ = -1.0;
      yield_until_ = -1.0;
    } else if (!yielding) {
      if (yield_until_ >= 0.0 && input.time >= yield_until_) {
        held_since_ = yield_until_;  // a backing away has ended: wait again
        yield_until_ = -1.0;
      }
      if (held_since_ < 0.0) held_since_ = input.time;
      if (yield_until_ < 0.0 && input.time - held_since_ >= config_.yield_after) {
        yield_until_ = input.time + config_.yield_time;
      }
    }
    if (yield_until_ >= 0.0 && input.time < yield_until_) {
      out.command = yieldCommand(input);
      out.ok = true;
      out.trajectory = rolloutTwist(pose, out.command, config_.plan_horizon, config_.plan_dt);
      return out;
    }
    v *= scale;
    const double curvature = 2.0 * std::sin(heading_error) / carrot_distance;
    if (std::abs(curvature) * v > max_turn) v = max_turn / std::abs(curvature);
    command.v = v;
    command.w = std::clamp(v * curvature, -max_turn, max_turn);
  }

  out.command = command;
  out.ok = true;
  out.trajectory = rolloutTwist(pose, command, config_.plan_horizon, config_.plan_dt);
  return out;
}

}  // namespace lookout::planner
