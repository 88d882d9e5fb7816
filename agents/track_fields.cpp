// The field lists of a human's `track:` block (agents/track.hpp).

#include "lookout/agents/track.hpp"

namespace lookout::agents {

const sim::FieldListOf<SwitchToSocialForce>& switchToSocialForceFields() {
  using S = SwitchToSocialForce;
  static const sim::FieldListOf<S> list = [] {
    sim::FieldListOf<S> l("When a recorded person stops replaying its track and walks by the social force.");
    l.number("within", &S::within, sim::between(0.0, 100.0)).unitIs("m")
        .means("once the robot's centre is this close to the person's, the person walks the rest of its track "
               "as a route at its `speed`, avoiding the robot by the social force, and does not replay again; "
               "0: never (the recording ignores the robot)");
    return l;
  }();
  return list;
}

const sim::FieldListOf<TrackConfig>& trackFields() {
  using T = TrackConfig;
  static const sim::FieldListOf<T> list = [] {
    sim::FieldListOf<T> l("A recorded person: positions over time read from a CSV file (`time,x,y`, optionally "
                          "`id`; docs/recorded-tracks.md), played back by linear interpolation instead of a "
                          "route. The person starts where the track is at time_offset, stands at the first point "
                          "before the first row's time and at the last point after the last row's.");
    l.text("file", &T::file)
        .means("the CSV file, relative to the scenario file (required)");
    l.text("id", &T::id)
        .means("the rows whose id column holds this value; needed when the file has an id column");
    l.number("time_offset", &T::time_offset, sim::between(-1e6, 1e6)).unitIs("s")
        .means("the file's time played when the trigger fires (then one second per second); the person "
               "stands where the track is then until the trigger fires; shifted by variation.humans.trigger_time");
    l.boolean("loop", &T::loop)
        .means("after the last row, from the first again (the last point must lie within 0.1 m of the first)");
    l.block("switch_to_social_force", &T::switch_to_social_force, switchToSocialForceFields());
    return l;
  }();
  return list;
}

}  // namespace lookout::agents
