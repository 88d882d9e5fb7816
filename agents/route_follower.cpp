// Route following. Arrival also counts when the human passes the waypoint
// (crosses the line through it square to the leg) close by: a human pushed
// aside by another would otherwise turn back for the last few centimetres.
//
// Braking: the desired speed near a stop is min(v0, sqrt(2 b d), d / tau) for
// the distance d left: the square-root law stops at a comfortable
// deceleration b, and the linear law near d = 0 (where the square root's slope
// is unbounded) makes holding a place a damped spring instead of a jitter.

#include "agents/route_follower.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::agents {

namespace {

// A wait shorter than this is over (rounding of repeated dt subtraction).
constexpr double kWaitDone = 1e-9;

bool stopsAt(const HumanConfig& human, int waypoint) {
  const bool last = waypoint + 1 == static_cast<int>(human.route.size());
  return human.route[waypoint].wait_s > 0.0 || (last && !human.loop);
}

bool reached(const HumanConfig& human, const HumanState& state, const Vec2& target) {
  const Vec2 offset = state.position - target;
  const double distance = offset.norm();
  if (distance <= human.route_params.arrival_radius) return true;
  const Vec2 leg = target - state.leg_start;
  return leg.squaredNorm() > 0.0 && offset.dot(leg) >= 0.0 &&
         distance <= human.route_params.pass_radius;
}

// Leaves waypoint next_waypoint for the next one, the first, or the end.
void depart(const HumanConfig& human, HumanState& state) {
  state.wait_left = 0.0;
  state.leg_start = human.route[state.next_waypoint].position;
  if (state.next_waypoint + 1 < static_cast<int>(human.route.size())) {
    ++state.next_waypoint;
  } else if (human.loop) {
    state.next_waypoint = 0;
  } else {
    state.finished = true;
    state.active = false;
  }
}

// Towards target, at most max_speed, slowing down to stop on it.
Vec2 approach(const HumanConfig& human, const Vec2& position, const Vec2& target,
              double max_speed) {
  const Vec2 offset = target - position;
  const double distance = offset.norm();
  if (distance == 0.0) return Vec2::Zero();
  const double braking = std::sqrt(2.0 * human.route_params.stop_deceleration * distance);
  const double spring = distance / human.social.relaxation_time;
  return std::min({max_speed, braking, spring}) / distance * offset;
}

}  // namespace

void startRoute(const HumanConfig& human, double time, HumanState& state) {
  state.started = true;
  state.start_time = time;
  state.leg_start = state.position;
  state.next_waypoint = 0;
  state.wait_left = 0.0;
  state.finished = human.route.empty();
  state.active = !state.finished;
}

void advanceRoute(const HumanConfig& human, double dt, HumanState& state) {
  if (!state.active) return;
  if (state.wait_left > 0.0) {
    state.wait_left -= dt;
    if (state.wait_left <= kWaitDone) depart(human, state);
    return;
  }
  const Waypoint& target = human.route[state.next_waypoint];
  if (!reached(human, state, target.position)) return;
  if (target.wait_s > 0.0) {
    state.wait_left = target.wait_s;
  } else {
    depart(human, state);
  }
}

Vec2 desiredVelocity(const HumanConfig& human, const HumanState& state) {
  const double v0 = human.preferred_speed;
  if (!state.started) return Vec2::Zero();
  if (state.finished) return approach(human, state.position, state.leg_start, v0);
  const Vec2& target = human.route[state.next_waypoint].position;
  if (state.wait_left > 0.0) return approach(human, state.position, target, v0);
  if (stopsAt(human, state.next_waypoint)) return approach(human, state.position, target, v0);
  const Vec2 offset = target - state.position;
  const double distance = offset.norm();
  return distance > 0.0 ? Vec2(v0 / distance * offset) : Vec2::Zero();
}

}  // namespace lookout::agents
