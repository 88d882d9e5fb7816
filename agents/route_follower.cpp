// Route following. Arrival also counts when the human passes the waypoint
// (crosses the line through it square to the leg) close by: a human pushed
// aside by another would otherwise turn back for the last few centimetres.
//
// Braking: a human that stops on a point (a waypoint with a wait, the end of
// the route) walks at most at the speed it can still stop from, sqrt(2 b d)
// for the distance d left and the comfortable deceleration b. Once the
// deceleration a = u^2 / (2 d) that stops it there from its speed u towards
// the point reaches b, it asks for the desired speed u - tau a, which the
// driving term (v_d - v) / tau turns into that deceleration exactly: feeding
// the profile speed itself would lag by b tau and overshoot by about 0.2 m.
// In the last 2 cm a spring d / tau holds it on the point (also while it waits).

#include "lookout/agents/route_follower.hpp"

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

// Within this distance (m) of a point it stops on, a human is held by a spring.
constexpr double kHoldZone = 0.02;

// Towards target, stopping on it (see the top of the file).
Vec2 stopOn(const HumanConfig& human, const HumanState& state, const Vec2& target) {
  const Vec2 offset = target - state.position;
  const double d = offset.norm();
  const double tau = human.social.relaxation_time;
  const double v0 = human.preferred_speed;
  if (d <= kHoldZone) return offset / tau;
  const Vec2 e = offset / d;
  const double u = state.velocity.dot(e);
  const double b = human.route_params.stop_deceleration;
  const double a = u > 0.0 ? u * u / (2.0 * d) : 0.0;
  if (a < b) return std::min(v0, std::sqrt(2.0 * b * d)) * e;
  return std::clamp(u - tau * a, -v0, v0) * e;
}

}  // namespace

void startRoute(const HumanConfig& human, double time, HumanState& state) {
  state.started = true;
  state.start_time = time;
  beginRoute(human, state);
}

void beginRoute(const HumanConfig& human, HumanState& state) {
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
  if (!state.started) return Vec2::Zero();
  if (state.finished) return stopOn(human, state, state.leg_start);
  const Vec2& target = human.route[state.next_waypoint].position;
  if (state.wait_left > 0.0 || stopsAt(human, state.next_waypoint)) return stopOn(human, state, target);
  const Vec2 offset = target - state.position;
  const double distance = offset.norm();
  return distance > 0.0 ? Vec2(human.preferred_speed / distance * offset) : Vec2::Zero();
}

}  // namespace lookout::agents
