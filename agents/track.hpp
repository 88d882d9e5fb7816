#pragma once
// A recorded track: a person's positions over time, read from a CSV file
// (agents/track_file.hpp) and played back in time instead of a route, until
// the robot comes close (docs/recorded-tracks.md).

#include <string>
#include <vector>

#include "lookout/sim/field_list.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::agents {

using sim::Vec2;

struct TrackPoint {
  double time = 0.0;  // s, the file's clock
  Vec2 position = Vec2::Zero();
  int line = 0;       // the CSV line it was read from, for warnings
};

// When the recorded person stops replaying and walks by the social force.
struct SwitchToSocialForce {
  double within = 0.0;  // m, robot centre to person centre; 0: never
};

// `track:` of one `humans:` item. The points are filled by the loader from
// the file; the other fields are in trackFields().
struct TrackConfig {
  std::string file;           // the CSV file (resolved by the loader); empty: no track
  std::string id;             // the rows of this id, for a file with an id column
  double time_offset = 0.0;   // s, the file's time shown when the trigger fires
  bool loop = false;          // after the last row, from the first again
  SwitchToSocialForce switch_to_social_force;
  std::vector<TrackPoint> points;  // strictly increasing in time, at least 2

  bool empty() const { return points.empty(); }
};

// The keys of `track:` (file, id, time_offset, loop, switch_to_social_force).
const sim::FieldListOf<TrackConfig>& trackFields();
const sim::FieldListOf<SwitchToSocialForce>& switchToSocialForceFields();

// Where a looping track may end: this close (m) to its first point, so that
// starting over moves the person by at most this in one step.
constexpr double kTrackLoopGap = 0.1;

enum class TrackPhase { Before, Playing, After };

// The track at the file's time `time`: linear interpolation between the two
// rows around it, the velocity of that segment (finite difference). Before
// the first row: the first point, standing; after the last: the last point,
// standing (a looping track is first wrapped into its span).
struct TrackSample {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  TrackPhase phase = TrackPhase::Before;
};
TrackSample sampleTrack(const TrackConfig& track, double time);

// A looping track's time past its last row wrapped back into its span; any
// other time as it is.
double wrapTrackTime(const TrackConfig& track, double time);

// The file's time that is played at episode time `time` for a person whose
// trigger fired at `start_time`.
double trackTime(const TrackConfig& track, double time, double start_time);

}  // namespace lookout::agents
