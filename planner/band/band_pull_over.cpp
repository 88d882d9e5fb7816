#include "lookout/planner/band/band_pull_over.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lookout/planner/pull_over.hpp"

namespace lookout::planner {

namespace {

// The follower's defaults for the ramp and the turn on the spot.
constexpr double kDecel = 0.25;         // m/s^2: speed at most sqrt(2 kDecel distance)
constexpr double kTurnGain = 2.0;       // 1/s
constexpr double kGap = 0.1;           // m between the robot's disc and anyone in its way
constexpr double kApproach = 0.05;     // m/s towards the robot, at least

}  // namespace

const sim::FieldListOf<BandPullOverConfig>& bandPullOverFields() {
  using sim::aboveUpTo;
  using sim::between;
  using C = BandPullOverConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("Pulling over: where the band would back the robot away from a person ahead, it backs "
                          "to a spot aside, away from them, and waits there for them to pass (every band profile).");
    l.boolean("enabled", &C::enabled)
        .means("true: pull over; false: the band's own command, backing straight if it does")
        .from(sim::FieldSource::Measured,
               "the library at seeds 1-20 and 21-40, with a creeping band re-seeded: on (README, \"Pulling over\")");
    l.number("near", &C::near, aboveUpTo(0.0, 100.0)).unitIs("m")
        .means("a visible person ahead within this, centre to centre, is given way to");
    l.number("trigger_speed", &C::trigger_speed, between(0.0, 10.0)).unitIs("m/s")
        .means("the band's command must back the robot faster than this");
    l.number("holder_speed", &C::holder_speed, between(0.0, 10.0)).unitIs("m/s")
        .means("only a person slower than this is given way to (the two stand off); a faster one is left to "
               "the band");
    l.number("wait", &C::wait, aboveUpTo(0.0, 600.0)).unitIs("s")
        .means("pulled over, the robot waits at most this long for the person to pass");
    return l;
  }();
  return list;
}

std::optional<Twist> BandPullOver::update(const LocalPlannerInput& input, const Twist& band_command,
                                          const sim::RobotDescription& robot, double clearance,
                                          double control_period) {
  if (input.time < last_time_) spot_.reset();
  last_time_ = input.time;
  if (!config_.enabled || input.field == nullptr || input.global_path == nullptr) return std::nullopt;
  const Pose2& pose = input.robot.pose;
  const Vec2 robot_at = pose.position();
  if (spot_) {
    if (input.time < until_ && !pullOverHolderPast(input, holder_)) {
      return pullOverStep(input, *spot_, robot.radius, robot.limits, kGap, kDecel, kTurnGain, clearance,
                          control_period);
    }
    spot_.reset();
    return std::nullopt;
  }
  if (!(band_command.v < -config_.trigger_speed)) return std::nullopt;
  const Vec2 heading(std::cos(pose.yaw), std::sin(pose.yaw));
  const PlannedHuman* holder = nullptr;
  double nearest = std::numeric_limits<double>::infinity();
  for (const PlannedHuman& human : input.humans) {
    if (!human.position.allFinite() || !human.velocity.allFinite()) continue;
    if (!(human.velocity.norm() < config_.holder_speed)) continue;
    // Coming at the robot, if slowly: someone who stands is gone round by
    // the band, not waited for.
    if (!(human.velocity.dot(robot_at - human.position) > kApproach * (robot_at - human.position).norm())) continue;
    const Vec2 offset = human.position - robot_at;
    const double distance = offset.norm();
    if (offset.dot(heading) > 0.0 && distance <= config_.near && distance < nearest) {
      holder = &human;
      nearest = distance;
    }
  }
  if (holder == nullptr) return std::nullopt;
  spot_ = pullOverSpot(pose, robot.radius, holder->position, holder->velocity * 1.0, clearance, kGap,
                       input.humans, *input.field);
  if (!spot_) return std::nullopt;
  until_ = input.time + config_.wait;
  holder_ = holder->id;
  return pullOverStep(input, *spot_, robot.radius, robot.limits, kGap, kDecel, kTurnGain, clearance, control_period);
}

}  // namespace lookout::planner
