// Pure pursuit with turn-in-place, goal slow-down and a stop for humans ahead.

#include "lookout/planner/simple/simple_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "lookout/planner/admissible_speed.hpp"
#include "lookout/planner/chord_clearance.hpp"
#include "lookout/planner/polyline.hpp"
#include "lookout/planner/rollout.hpp"
#include "lookout/planner/pull_over.hpp"
#include "lookout/sim/field_checks.hpp"

namespace lookout::planner {

namespace {

// The control period the admissible speed assumes a command is held for (as
// the band planner's control_period).
constexpr double kControlPeriod = 0.1;

bool finitePose(const Pose2& pose) {
  return std::isfinite(pose.x) && std::isfinite(pose.y) && std::isfinite(pose.yaw);
}

bool finitePath(const std::vector<Vec2>& path) {
  return std::all_of(path.begin(), path.end(), [](const Vec2& p) { return p.allFinite(); });
}

double distanceToPolyline(const Vec2& p, const std::vector<Vec2>& points) {
  if (points.empty()) return std::numeric_limits<double>::infinity();
  double least = (p - points.front()).norm();
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    least = std::min(least, sim::distanceToSegment(p, {points[i], points[i + 1]}));
  }
  return least;
}

// The points of `points` strictly between arc lengths from and to, then the
// point at `to` (nothing when to <= from).
void appendBetween(const std::vector<Vec2>& points, double from, double to, std::vector<Vec2>& out) {
  if (!(to > from)) return;
  double arc = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) arc += (points[i] - points[i - 1]).norm();
    if (arc >= to) break;
    if (arc > from) out.push_back(points[i]);
  }
  out.push_back(pointAtArcLength(points, to));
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
        .means("added to the robot's radius on each side of the way ahead (the chord to the carrot, then the "
               "path): a human inside, in front of the robot, is ahead");
    l.number("yield_after", &C::yield_after, between(0.0, 3600.0)).unitIs("s")
        .means("held by a human ahead this long, the robot goes round them or backs away (0: never, the robot "
               "waits)");
    l.number("held_speed", &C::held_speed, between(0.0, 10.0)).unitIs("m/s")
        .means("a human ahead who keeps the robot under this speed holds it (a stop, or a creep at the stop "
               "distance): yield_after counts from then");
    l.number("yield_speed", &C::yield_speed, aboveUpTo(0.0, 10.0)).unitIs("m/s")
        .means("backing away, at most robot.limits.max_backward");
    l.number("yield_time", &C::yield_time, aboveUpTo(0.0, 60.0)).unitIs("s")
        .means("how long each backing away lasts; then the robot waits yield_after again");
    l.number("pass_still_speed", &C::pass_still_speed, between(0.0, 10.0)).unitIs("m/s")
        .means("held (yield_after) by a human who moved slower than this over the hold, the robot goes round "
               "them on a detour (the path shifted sideways) clear of the walls, if either side has room, "
               "instead of pulling over or backing away (0: never)");
    l.number("pass_gap", &C::pass_gap, between(0.0, 10.0)).unitIs("m")
        .means("surface to surface, the gap the detour keeps from the standing human");
    l.boolean("pull_over", &C::pull_over)
        .means("giving way to a human who is walking (or cannot be gone round), the robot backs to a spot "
               "behind it and aside, away from them, and waits there for them to pass (true), or backs "
               "straight away along its heading (false)");
    l.number("pull_over_wait", &C::pull_over_wait, aboveUpTo(0.0, 600.0)).unitIs("s")
        .means("pulled over, the robot waits at most this long for the human to pass, then follows the path "
               "again");
    l.number("pull_over_turned_back", &C::pull_over_turned_back, between(0.0, 100.0)).unitIs("m")
        .means("pulled over, the robot follows the path again once the human it gives way to, not yet past, "
               "is this much farther from it than the nearest they came while it waited (they turned back); "
               "0: it waits for them to pass or for pull_over_wait");
    l.boolean("admissible_speed", &C::admissible_speed)
        .means("lower the forward speed until braking to rest from it keeps the robot radius plus "
               "clearance_margin from the walls (true), or not (false)");
    l.number("plan_horizon", &C::plan_horizon, aboveUpTo(0.0, 60.0)).unitIs("s").means("length of the reported trajectory");
    l.number("plan_dt", &C::plan_dt, between(0.001, 10.0)).unitIs("s").means("time between the reported trajectory's poses");
    l.relation("plan_horizon", "must be at most 1000 plan_dt steps",
               [](const C& c) { return c.plan_horizon / c.plan_dt <= 1000.0; });
    l.relation("min_lookahead", "must not exceed lookahead", [](const C& c) { return c.min_lookahead <= c.lookahead; });
    l.relation("stop_distance", "must be less than slow_distance",
               [](const C& c) { return c.stop_distance < c.slow_distance; });
    l.relation("pass_gap", "must exceed corridor_margin (the human beside the detour must be out of its way)",
               [](const C& c) { return c.pass_still_speed == 0.0 || c.pass_gap > c.corridor_margin; });
    return l;
  }();
  return list;
}

SimpleFollower::SimpleFollower(const SimpleFollowerConfig& config, const sim::RobotDescription& robot)
    : config_(config), robot_(robot) {
  sim::checkFields(simpleFollowerFields(), config);
  sim::checkRobotDescription(robot);
}

std::vector<Vec2> wayAhead(const Vec2& robot, const std::vector<Vec2>& route, double carrot_arc, double end_arc) {
  std::vector<Vec2> way{robot};
  if (route.empty()) return way;
  way.push_back(pointAtArcLength(route, carrot_arc));
  appendBetween(route, carrot_arc, end_arc, way);
  return way;
}

HumanAhead humanAhead(const Pose2& pose, double robot_radius, const std::vector<Vec2>& route, double route_arc,
                      double carrot_arc, const std::vector<PlannedHuman>& humans, const SimpleFollowerConfig& config) {
  const Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
  HumanAhead ahead;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < humans.size(); ++i) {
    const PlannedHuman& human = humans[i];
    if (!human.position.allFinite() || !std::isfinite(human.radius)) continue;
    // Ahead of the robot's centre, the disc within the half-width of the way ahead.
    const Vec2 offset = human.position - pose.position();
    if (offset.dot(heading) <= 0.0) continue;
    const double half_width = robot_radius + config.corridor_margin + human.radius;
    const double end_arc =
        std::max(carrot_arc, route_arc + config.slow_distance + 2.0 * (robot_radius + human.radius) +
                                 config.corridor_margin);
    if (distanceToPolyline(human.position, wayAhead(pose.position(), route, carrot_arc, end_arc)) >= half_width) {
      continue;
    }
    const double gap = offset.norm() - robot_radius - human.radius;
    const double factor = std::clamp((gap - config.stop_distance) / (config.slow_distance - config.stop_distance),
                                     0.0, 1.0);
    if (factor < ahead.scale || (factor == ahead.scale && ahead.index >= 0 && gap < nearest)) {
      ahead.scale = factor;
      ahead.index = static_cast<int>(i);
      nearest = gap;
    }
  }
  return ahead;
}

std::vector<Vec2> passingDetour(const Vec2& robot, const std::vector<Vec2>& path, const PlannedHuman& human,
                                double robot_radius, const SimpleFollowerConfig& config,
                                const sim::DistanceField* field, double* pass_end) {
  if (field == nullptr || path.size() < 2 || !robot.allFinite() || !human.position.allFinite() ||
      !std::isfinite(human.radius)) {
    return {};
  }
  constexpr double kStep = 0.1;  // m between the detour's points
  const double s_robot = projectOntoPath(path, robot).arc_length;
  const PathProjection at_human = projectOntoPath(path, human.position);
  const double s_human = at_human.arc_length;
  // The path's left normal at arc length s (zero where it has no direction).
  auto normal = [&](double s) -> Vec2 {
    const Vec2 t = directionAtArcLength(path, s);
    return Vec2(-t.y(), t.x());
  };
  const Vec2 n_human = normal(s_human);
  if (n_human.isZero()) return {};
  const double d = robot_radius + human.radius + config.pass_gap;  // pass_distance
  const double lateral = (human.position - at_human.point).dot(n_human);
  const double clearance = robot_radius + config.clearance_margin;
  const double first_floor = std::min(clearance, field->clearance(robot)) - 1e-3;
  const double keep_out = robot_radius + config.corridor_margin + human.radius;
  std::vector<Vec2> best;
  double best_clearance = -1.0, best_end = 0.0;
  for (const double side : {1.0, -1.0}) {
    const double offset = lateral + side * d;
    const double ramp = std::max(std::abs(offset), 0.3);
    const double ramp_out = 2.0 * ramp;  // back more gently: a slow-turning base weaves out of 45 degrees
    const double in_start = std::max(s_robot, s_human - d - ramp), in_end = s_human - d;
    const double out_start = s_human + d, out_end = s_human + d + ramp_out;
    if (!(in_end > in_start)) continue;  // no room left to move over before the human
    auto weight = [&](double s) {
      return std::clamp(std::min((s - in_start) / (in_end - in_start), (out_end - s) / ramp_out), 0.0, 1.0);
    };
    // Every kStep of the path from the robot on, and the ends of the ramps.
    std::vector<double> arcs{in_end, out_start, out_end, out_end + 3.0};
    for (double s = s_robot + kStep; s < out_end + 3.0; s += kStep) arcs.push_back(s);
    std::sort(arcs.begin(), arcs.end());
    std::vector<Vec2> points{robot};
    double arc = 0.0, end_arc = 0.0, least = std::numeric_limits<double>::infinity();
    bool ok = true;
    for (std::size_t i = 0; ok && i < arcs.size(); ++i) {
      const double s = arcs[i];
      const Vec2 q = pointAtArcLength(path, s) + offset * weight(s) * normal(s);
      const Vec2& last = points.back();
      if ((q - last).norm() < 1e-9) continue;
      ok = chordKeepsClearance(*field, last, q, points.size() == 1 ? first_floor : clearance) &&
           sim::distanceToSegment(human.position, {last, q}) >= keep_out;
      if (s >= in_end && s <= out_start) least = std::min(least, field->clearance(q));
      arc += (q - last).norm();
      if (s <= out_end) end_arc = arc;
      points.push_back(q);
    }
    if (ok && least > best_clearance) {
      best_clearance = least;
      best = std::move(points);
      best_end = end_arc;
    }
  }
  if (pass_end != nullptr && !best.empty()) *pass_end = best_end;
  return best;
}

Twist SimpleFollower::yieldCommand(const LocalPlannerInput& input) const {
  const Pose2& pose = input.robot.pose;
  const double speed = std::min(config_.yield_speed, robot_.limits.max_backward);
  // The way behind: the chord to where a plan_horizon of backing would end.
  const Vec2 behind = pose.position() - speed * config_.plan_horizon * Vec2(std::cos(pose.yaw), std::sin(pose.yaw));
  if (input.field != nullptr &&
      !chordKeepsClearance(*input.field, pose.position(), behind, robot_.radius + config_.clearance_margin)) {
    return Twist{};
  }
  return Twist{-speed, 0.0};
}

LocalPlannerOutput SimpleFollower::pullOverOutput(const LocalPlannerInput& input) const {
  LocalPlannerOutput out;
  out.mode = PlannerMode::Normal;
  out.ok = true;
  out.command = pullOverStep(input, *pull_over_spot_, robot_.radius, robot_.limits, config_.corridor_margin,
                             config_.goal_decel, config_.turn_gain, robot_.radius + config_.clearance_margin,
                             kControlPeriod, config_.admissible_speed);
  out.trajectory = rolloutTwist(input.robot.pose, out.command, config_.plan_horizon, config_.plan_dt);
  return out;
}

bool SimpleFollower::holderTurnedBack(const LocalPlannerInput& input) {
  if (!(config_.pull_over_turned_back > 0.0)) return false;
  for (const PlannedHuman& h : input.humans) {
    if (h.id != pull_over_holder_ || !h.position.allFinite()) continue;
    const double distance = (h.position - input.robot.pose.position()).norm();
    pull_over_nearest_ = std::min(pull_over_nearest_, distance);
    return distance > pull_over_nearest_ + config_.pull_over_turned_back;
  }
  return false;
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

  // Pulled over for a human walking up: until they are past, or the wait is over.
  if (pull_over_spot_) {
    if (input.time < pull_over_until_ && !pullOverHolderPast(input, pull_over_holder_) && !holderTurnedBack(input)) {
      return pullOverOutput(input);
    }
    pull_over_spot_.reset();
    held_since_ = -1.0;
    holder_id_ = -1;
  }

  // Going round a standing human: the detour is the route until the robot is past them.
  if (!detour_.empty()) {
    const PathProjection on_detour = projectOntoPath(detour_, robot);
    if (on_detour.arc_length >= detour_end_ || on_detour.distance > 1.0) detour_.clear();
  }
  const std::vector<Vec2>& route = detour_.empty() ? path : detour_;

  // The carrot: lookahead metres on from the robot's projection onto the route.
  const PathProjection projection = projectOntoPath(route, robot);
  const double remaining =
      std::max(to_end, polylineLength(path) - projectOntoPath(path, robot).arc_length);
  double lookahead = config_.lookahead;
  Vec2 carrot = pointAtArcLength(route, projection.arc_length + lookahead);
  if (input.field != nullptr) {
    const double clearance = robot_.radius + config_.clearance_margin;
    while (lookahead > config_.min_lookahead && !chordKeepsClearance(*input.field, robot, carrot, clearance)) {
      lookahead = std::max(config_.min_lookahead, 0.5 * lookahead);
      carrot = pointAtArcLength(route, projection.arc_length + lookahead);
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
    const HumanAhead ahead = humanAhead(pose, robot_.radius, route, projection.arc_length,
                                        projection.arc_length + lookahead, input.humans, config_);
    const double scale = ahead.scale;
    const PlannedHuman* holder = ahead.index >= 0 ? &input.humans[static_cast<std::size_t>(ahead.index)] : nullptr;
    // Held: a human ahead keeps the robot under held_speed (at a stop, or
    // creeping at the stop distance, as a person it pushes back may let it).
    const bool held = holder != nullptr && v * scale < config_.held_speed;
    // Giving way (see the header): held long enough, go round a standing
    // human, or back away for yield_time whatever the gap does meanwhile, then
    // wait again.
    const bool yielding = yield_until_ >= 0.0 && input.time < yield_until_;
    if (config_.yield_after <= 0.0 || (!held && !yielding)) {
      held_since_ = -1.0;
      yield_until_ = -1.0;
      holder_id_ = -1;
    } else if (!yielding) {
      if (yield_until_ >= 0.0 && input.time >= yield_until_) {
        held_since_ = yield_until_;  // a backing away has ended: wait again
        yield_until_ = -1.0;
        holder_id_ = -1;
      }
      if (held_since_ < 0.0) held_since_ = input.time;
      // Where the holder was when it began to hold the robot: how fast it
      // moves is measured over the hold (the tracker's velocity, from
      // successive noisy positions, is too noisy to tell a standing person).
      if (holder != nullptr && (holder->id != holder_id_ || holder_id_ < 0)) {
        holder_id_ = holder->id;
        holder_from_ = holder->position;
        holder_since_ = input.time;
      }
      if (yield_until_ < 0.0 && input.time - held_since_ >= config_.yield_after) {
        const double watched = input.time - holder_since_;
        const double speed = holder == nullptr ? std::numeric_limits<double>::infinity()
                             : watched >= 0.5  ? (holder->position - holder_from_).norm() / watched
                             : holder->velocity.allFinite() ? holder->velocity.norm()
                                                            : std::numeric_limits<double>::infinity();
        if (holder != nullptr && config_.pass_still_speed > 0.0 && speed < config_.pass_still_speed) {
          double pass_end = 0.0;
          std::vector<Vec2> detour =
              passingDetour(robot, path, *holder, robot_.radius, config_, input.field, &pass_end);
          if (!detour.empty()) {
            // Take the detour from here: the hold starts over on it.
            detour_ = std::move(detour);
            detour_end_ = pass_end;
            held_since_ = -1.0;
            holder_id_ = -1;
            return plan(input);
          }
        }
        detour_.clear();
        if (config_.pull_over && holder != nullptr && input.field != nullptr) {
          // holder_id_ is the holder's: it was set above when the holder changed.
          pull_over_spot_ = pullOverSpot(pose, robot_.radius, holder->position, holder->position - holder_from_,
                                         robot_.radius + config_.clearance_margin, config_.corridor_margin,
                                         input.humans, *input.field);
          if (pull_over_spot_) {
            pull_over_until_ = input.time + config_.pull_over_wait;
            pull_over_holder_ = holder->id;
            pull_over_nearest_ = (holder->position - robot).norm();
            held_since_ = -1.0;
            holder_id_ = -1;
            return pullOverOutput(input);
          }
        }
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
    // Admissible speed (see the header): the turn rate kept, the speed lowered
    // until braking from it keeps off the walls.
    if (config_.admissible_speed && input.field != nullptr && command.v > 0.0) {
      const double clearance = robot_.radius + config_.clearance_margin;
      auto keeps_clear = [&](double speed) {
        return brakingKeepsClear(pose, input.robot.twist, {speed, command.w}, limits, kControlPeriod,
                                 *input.field, clearance);
      };
      command.v = admissibleSpeedBy(command.v, keeps_clear);
    }
  }

  out.command = command;
  out.ok = true;
  out.trajectory = rolloutTwist(pose, command, config_.plan_horizon, config_.plan_dt);
  return out;
}

}  // namespace lookout::planner
