// Sampling a recorded track (track.hpp): linear interpolation in time, the
// segment's own velocity.

#include "lookout/agents/track.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::agents {

TrackSample sampleTrack(const TrackConfig& track, double time) {
  TrackSample sample;
  if (track.points.empty()) return sample;
  const TrackPoint& first = track.points.front();
  const TrackPoint& last = track.points.back();
  time = wrapTrackTime(track, time);
  if (time < first.time) {
    sample.position = first.position;
    return sample;
  }
  if (time >= last.time) {
    sample.position = last.position;
    sample.phase = TrackPhase::After;
    return sample;
  }
  // The segment [a, b] with a.time <= time < b.time.
  const auto after = std::upper_bound(track.points.begin(), track.points.end(), time,
                                      [](double t, const TrackPoint& p) { return t < p.time; });
  const TrackPoint& b = *after;
  const TrackPoint& a = *(after - 1);
  const double duration = b.time - a.time;
  const double s = (time - a.time) / duration;
  sample.position = a.position + s * (b.position - a.position);
  sample.velocity = (b.position - a.position) / duration;
  sample.phase = TrackPhase::Playing;
  return sample;
}

double wrapTrackTime(const TrackConfig& track, double time) {
  if (track.points.empty()) return time;
  const double first = track.points.front().time;
  const double last = track.points.back().time;
  const double span = last - first;
  return track.loop && time >= last && span > 0.0 ? first + std::fmod(time - first, span) : time;
}

double trackTime(const TrackConfig& track, double time, double start_time) {
  return time - start_time + track.time_offset;
}

}  // namespace lookout::agents
