// Checks of a human's configuration; each broken rule names its key. The
// keys humanFields() and the trigger's kind declare are checked by their
// lists' rules, the rest by hand.

#include "lookout/agents/human_checks.hpp"

#include <cmath>
#include <string>

#include "lookout/sim/field_checks.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::agents {

namespace {

class Checker {
 public:
  explicit Checker(int index) : prefix_("humans[" + std::to_string(index) + "].") {}

  const std::string& prefix() const { return prefix_; }

  void require(bool ok, const std::string& key, const std::string& rule) const {
    if (!ok) throw sim::InputError("", 0, prefix_ + key, rule);
  }
  void positive(double value, const std::string& key) const {
    require(std::isfinite(value) && value > 0.0, key, "must be a finite number > 0");
  }
  void nonNegative(double value, const std::string& key) const {
    require(std::isfinite(value) && value >= 0.0, key, "must be a finite number >= 0");
  }
  void finite(const Vec2& value, const std::string& key) const {
    require(value.allFinite(), key, "must be a finite point");
  }
  // The disc of radius r around p does not overlap a wall.
  void clear(const sim::DistanceField& field, const Vec2& p, double r, const std::string& key) const {
    if (!field.grid().contains(p)) return;  // no walls beyond the grid
    const double clearance = field.clearance(p);
    require(clearance >= r, key,
            "the human's disc overlaps a wall there (clearance " + std::to_string(clearance) +
                " m < radius " + std::to_string(r) + " m)");
  }

 private:
  std::string prefix_;
};

// A recorded person: the track's own keys, its rows (which the CSV reader
// has checked for a file; a config built in code is checked here), and no
// route beside it.
void checkTrack(const HumanConfig& human, const Checker& c) {
  const TrackConfig& track = human.track;
  sim::checkFields(trackFields(), track, c.prefix() + "track.");
  c.require(human.route.empty(), "route", "a recorded person follows its track: give a route or a track, not both");
  c.require(!human.loop, "loop", "a recorded person loops with track.loop");
  c.require(track.points.size() >= 2, "track", "a track needs at least 2 rows");
  for (std::size_t k = 0; k < track.points.size(); ++k) {
    const TrackPoint& p = track.points[k];
    const std::string key = "track.points[" + std::to_string(k) + "]";
    c.require(std::isfinite(p.time), key, "the time must be finite");
    c.finite(p.position, key);
    c.require(k == 0 || p.time > track.points[k - 1].time, key, "times must increase strictly");
  }
  const double gap = (track.points.back().position - track.points.front().position).norm();
  c.require(!track.loop || gap <= kTrackLoopGap, "track.loop",
            "a looping track must end within " + sim::numberText(kTrackLoopGap) + " m of its first point (it ends " +
                sim::numberText(gap) + " m from it)");
}

}  // namespace

void checkHuman(const HumanConfig& human, int index, const sim::DistanceField& field) {
  const Checker c(index);
  // The keys the field list declares (the reaction and its social force too).
  sim::checkFields(humanFields(), human, c.prefix());

  // The trigger's parameters, by its kind's list.
  const Trigger& trigger = human.trigger.kind();
  sim::checkFields(trigger.fields(), trigger.parameters(), c.prefix() + "trigger.");

  // What no list declares: the route's following, the waypoints, and where
  // the disc stands on the map.
  const RouteParams& r = human.route_params;
  c.positive(r.arrival_radius, "route_params.arrival_radius");
  c.nonNegative(r.pass_radius, "route_params.pass_radius");
  c.positive(r.stop_deceleration, "route_params.stop_deceleration");

  // A recorded person's start is on its record, checked by the loader where
  // the file puts it; a varied time_offset may move it near a wall.
  if (human.track.empty()) c.clear(field, human.start, human.radius, "start");
  for (std::size_t k = 0; k < human.route.size(); ++k) {
    const std::string key = "route[" + std::to_string(k) + "]";
    c.finite(human.route[k].position, key);
    c.nonNegative(human.route[k].wait_s, key + ".wait");
    c.clear(field, human.route[k].position, human.radius, key);
  }
  if (!human.track.empty()) checkTrack(human, c);
}

}  // namespace lookout::agents
