#pragma once
// The visible-human tracker: which humans the full scan sees, and what the
// planner may know about them. Identity is given (the simulator's index), but
// position comes from the observation (optionally noisy) and velocity from
// successive observations only, never from the simulator. A human out of
// sight is kept for a while with its last estimate, then forgotten.

#include <map>
#include <vector>

#include "lookout/perception/lidar.hpp"
#include "lookout/perception/perception_result.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/field_list.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::perception {

// Each field's rule, unit, source and meaning are in trackerFields().
struct TrackerConfig {
  int min_beams = 3;                   // rays
  double forget_time = 2.0;            // s
  double position_noise_stddev = 0.0;  // m
  double velocity_smoothing = 0.5;     // weight, (0, 1]
  bool alpha_beta = false;             // an alpha-beta filter instead (position and velocity)
  double alpha = 0.55;                 // its position gain
  double beta = 0.22;                  // its velocity gain
  double prediction_horizon = 3.0;     // s
  double prediction_dt = 0.1;          // s
  double unseen_uncertainty_rate = 0.3;  // m/s, growth of an unseen track's uncertainty
  bool predict_along_walls = true;     // the prediction turns along walls (wall_prediction.hpp)
  double wall_margin = 0.1;            // m beyond the person's radius where it turns
};

// The keys of `perception.tracker`.
const sim::FieldListOf<TrackerConfig>& trackerFields();

// True when human `index` of the scanned list is inside the scan's field of
// view and range (by its centre) and at least min_beams rays hit it.
bool humanVisible(const Scan& full_scan, const HumanCircle& human, int index, int min_beams);

class HumanTracker {
 public:
  // Throws sim::ConfigError (field "tracker.<key>") for a config its field
  // list refuses. With a field (which must outlive the tracker) and
  // predict_along_walls, predictions turn along its walls; without, they are
  // straight.
  explicit HumanTracker(const TrackerConfig& config = {}, const sim::DistanceField* field = nullptr);

  // One control step at `time`: `full_scan` was taken among `humans`
  // (its hit_human indexes that list). Position noise, when configured, is
  // drawn from rng for each visible human in list order, x then y. Returns the
  // tracks, visible now or seen within forget_time, sorted by id.
  std::vector<TrackedHuman> update(double time, const Scan& full_scan, const std::vector<HumanCircle>& humans,
                                   sim::Rng& rng);

  void reset() { tracks_.clear(); }
  const TrackerConfig& config() const { return config_; }

 private:
  struct Track {
    Vec2 position = Vec2::Zero();  // last observation, or the filter's estimate (alpha_beta)
    Vec2 velocity = Vec2::Zero();
    double radius = 0.3;
    double last_seen = 0.0;        // s
    double yaw = 0.0;              // heading of the last non-zero velocity
    bool has_velocity = false;     // two observations so far
  };
  TrackedHuman report(int id, const Track& track, double time, bool visible) const;

  TrackerConfig config_;
  const sim::DistanceField* field_ = nullptr;
  std::map<int, Track> tracks_;  // by human id
};

}  // namespace lookout::perception
