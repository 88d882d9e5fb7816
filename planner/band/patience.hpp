#pragma once
// Patience: a robot the human-aware terms hold without progress for long
// lets people come closer, a little more each second, until it gets by.
//
// The human-aware terms keep min_distance (0.6 m) between the robot's
// surface and each person's disc. A person who stands where the way is
// narrower than that (the ward's visitor at the door the robot must enter)
// holds the robot for good: the paper's freezing robot. So progress is
// watched: the way left to the goal along the global path must shrink by
// `progress` metres every `after` seconds; once it has not, the people's
// discs are planned `relief` metres smaller, growing at relief_rate per
// second of waiting beyond `after` up to max_relief, and back to 0 at the
// next progress. Relief 0 leaves the plan as before, bit for bit.

#include <optional>
#include <vector>

#include "lookout/sim/field_list.hpp"
#include "lookout/sim/geometry.hpp"

namespace lookout::planner {

struct PatienceConfig {
  bool enabled = true;
  double after = 10.0;       // s without progress before any relief
  double progress = 0.3;     // m of way to the goal that count as progress
  double relief_rate = 0.05;  // m of disc per second of waiting beyond `after`
  double max_relief = 0.45;   // m: the human-aware terms then keep 0.15 m
};

// The `planner.teb.patience` keys.
const sim::FieldListOf<PatienceConfig>& patienceFields();

class Patience {
 public:
  explicit Patience(const PatienceConfig& config = {}) : config_(config) {}

  // The relief (m) at `time` (s, episode time) for a robot with `remaining`
  // metres of global path to the goal. A time earlier than the last one seen
  // starts afresh (a new episode).
  double update(double time, double remaining);

 private:
  PatienceConfig config_;
  std::optional<double> last_time_;
  double reference_ = 0.0;  // the way left at the last progress
  double since_ = 0.0;      // s: the time of the last progress
};

// Metres of `path` left from the robot's projection onto it to its end.
double remainingAlong(const std::vector<sim::Vec2>& path, const sim::Vec2& robot);

}  // namespace lookout::planner
