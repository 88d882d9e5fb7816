#pragma once
// Pulling over for the band planners: where the band would back the robot
// away from a person ahead, it backs aside instead (planner/pull_over.hpp)
// and waits there until they are past.
//
// At the blind L-corner the person comes down the upper leg, the robot meets
// her in the corner, and the band backs it away down the lower corridor, on
// its centre line: the way she goes, with too little room beside the robot
// for her to pass. She follows it and, when it stops to turn aside, walks
// into it (cohan touched her in 10 of 20 runs). So when a solved band's
// command backs the robot (v below -trigger_speed) with a visible person
// ahead of it (in the half-plane its heading faces) within `near` metres
// centre to centre, the nearest such person is given way to: the robot backs
// to the spot aside (her velocity over the last second standing in for her
// move; the robot's radius plus the fallback's wall margin kept from the
// walls) and stands there until she is past along the global path, out of
// sight, or `wait` seconds are over; then the band drives again. While
// pulled over the band is still solved each cycle (its state stays warm);
// its command is not used. Not while patience (patience.hpp) relieves a
// wait: that is the way out of a freeze, and backing aside undoes the
// progress it counts (the ward at seed 10 then timed out). Off (enabled
// false), the planner is as it was before pulling over, bit for bit.
//
// On by default since a band stuck creeping is re-seeded
// (band.fresh_band_slowness): alone, over the library at seeds 1-20, it took
// cohan's runs touching the L-corner's person from 10 to 3 but timed one
// cohan ward run out (seed 12) at the visitor who stands at her route's end,
// where the band crept; with the re-seeding no run times out (README,
// "Pulling over, for the band planners").

#include <optional>

#include "lookout/planner/local_planner.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/robot_description.hpp"

namespace lookout::planner {

struct BandPullOverConfig {
  bool enabled = true;
  double near = 2.0;           // m, centre to centre
  double trigger_speed = 0.05;  // m/s: a band backing faster than this
  double holder_speed = 0.3;   // m/s: from a person slower than this (a standoff)
  double wait = 8.0;           // s at most, pulled over
};

// The `planner.teb.pull_over` keys.
const sim::FieldListOf<BandPullOverConfig>& bandPullOverFields();

class BandPullOver {
 public:
  explicit BandPullOver(const BandPullOverConfig& config = {}) : config_(config) {}

  // The command this cycle, given the band's: the pull-over's while pulling
  // over (none: use the band's). clearance: from the robot's centre to walls.
  std::optional<Twist> update(const LocalPlannerInput& input, const Twist& band_command,
                              const sim::RobotDescription& robot, double clearance, double control_period);

  bool active() const { return spot_.has_value(); }
  // Stops pulling over (the next update may begin afresh).
  void cancel() { spot_.reset(); }

 private:
  BandPullOverConfig config_;
  std::optional<Vec2> spot_;
  double until_ = 0.0;  // s
  int holder_ = -1;
  double last_time_ = -1.0;  // s: an earlier time starts afresh (a new episode)
};

}  // namespace lookout::planner
