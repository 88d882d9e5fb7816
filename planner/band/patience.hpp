#pragma once
// Patience: a band planner held without progress first backs away, then (the
// human-aware profiles) lets people come closer, a little more each second,
// until it gets by.
//
// Two ways a person holds a robot for good (the paper's freezing robot): she
// wants to come through where the robot stands (the doorway: both wait for
// the other), or she stands where the way is narrower than the human-aware
// terms' min_distance (0.6 m) allows (the ward's visitor at the door the
// robot must enter). So progress is watched: the way left to the goal along
// the global path must shrink by `progress` metres every `after` seconds.
// Once it has not, the robot backs straight away for retreat_time at
// retreat_speed (when a visible person is within retreat_near and the way
// behind is clear), making room, and again every after + retreat_time while
// the wait lasts; if that does not bring progress either, the people's discs
// are planned `relief` metres smaller, growing at relief_rate per second of
// waiting beyond after + retreat_time up to max_relief; after
// the next progress the relief fades at the same rate (dropping it at once
// would push the robot back before it is past). Without a wait the plan is
// as before, bit for bit.

#include <optional>
#include <vector>

#include "lookout/sim/field_list.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

struct PatienceConfig {
  bool enabled = true;
  double after = 10.0;       // s without progress before any relief
  double progress = 0.3;     // m of way to the goal that count as progress
  double retreat_time = 3.0;   // s of backing away, once the wait is over
  double retreat_speed = 0.2;  // m/s
  double retreat_near = 2.0;   // m, centre to centre: a person this near is what holds the robot
  double relief_rate = 0.05;   // m of disc per second of waiting beyond after + retreat_time
  double max_relief = 0.45;    // m: the human-aware terms then keep 0.15 m
};

// What the wait calls for this cycle.
struct PatienceStep {
  bool retreat = false;  // back away (see the top of the file)
  double relief = 0.0;   // m off the people's discs
};

// The `planner.teb.patience` keys.
const sim::FieldListOf<PatienceConfig>& patienceFields();

class Patience {
 public:
  explicit Patience(const PatienceConfig& config = {}) : config_(config) {}

  // The step at `time` (s, episode time) for a robot with `remaining` metres
  // of global path to the goal. A time earlier than the last one seen starts
  // afresh (a new episode).
  PatienceStep update(double time, double remaining);

 private:
  PatienceConfig config_;
  std::optional<double> last_time_;
  double reference_ = 0.0;  // the way left at the last progress
  double since_ = 0.0;      // s: the time of the last progress
  double last_relief_ = 0.0;    // m, the last step's
  double carried_ = 0.0;        // m: the relief at the last progress, fading since
  double carried_since_ = 0.0;  // s
};

// Metres of `path` left from the robot's projection onto it to its end.
double remainingAlong(const std::vector<sim::Vec2>& path, const sim::Vec2& robot);

}  // namespace lookout::planner
