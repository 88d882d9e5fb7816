// Replaying a recorded track (track_player.hpp).

#include "lookout/agents/track_player.hpp"

#include "lookout/agents/route_follower.hpp"

namespace lookout::agents {

namespace {

Vec2 capNorm(const Vec2& v, double max) {
  const double norm = v.norm();
  return norm > max ? Vec2(v * (max / norm)) : v;
}

}  // namespace

Vec2 trackStart(const TrackConfig& track) { return sampleTrack(track, track.time_offset).position; }

void startTrack(double time, HumanState& state) {
  state.started = true;
  state.start_time = time;
  state.replaying = true;
}

void advanceTrack(const HumanConfig& human, double time, HumanState& state) {
  if (!state.replaying) return;
  const TrackPhase phase = sampleTrack(human.track, trackTime(human.track, time, state.start_time)).phase;
  state.active = phase == TrackPhase::Playing;
  state.finished = phase == TrackPhase::After;
}

Vec2 playbackVelocity(const HumanConfig& human, const HumanState& state, double time, double dt) {
  const double t = trackTime(human.track, time, state.start_time);
  const TrackSample now = sampleTrack(human.track, t);
  const TrackSample next = sampleTrack(human.track, t + dt);
  const Vec2 along = (next.position - now.position) / dt;
  const Vec2 back = capNorm((now.position - state.position) / dt, kTrackCatchUpSpeed);
  const Vec2 velocity = along + back;
  return velocity.allFinite() ? velocity : Vec2::Zero();
}

bool switchesToSocialForce(const HumanConfig& human, const HumanState& state, const Vec2& robot) {
  const double within = human.track.switch_to_social_force.within;
  return state.replaying && within > 0.0 && (robot - state.position).norm() <= within;
}

void switchToSocialForce(HumanConfig& human, double time, HumanState& state) {
  const TrackConfig& track = human.track;
  const double t = wrapTrackTime(track, trackTime(track, time, state.start_time));
  human.route.clear();
  human.loop = false;
  for (const TrackPoint& p : track.points) {
    if (p.time > t) human.route.push_back({p.position, 0.0});
  }
  state.replaying = false;
  beginRoute(human, state);
}

}  // namespace lookout::agents
