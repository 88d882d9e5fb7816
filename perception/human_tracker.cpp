// Velocity by exponentially smoothed finite differences: the first difference
// is taken as it is, each later one moves the estimate by velocity_smoothing of
// the way. Successive observations of a steady walker give its velocity
// exactly; noise is averaged down.

#include "lookout/perception/human_tracker.hpp"

#include <cmath>
#include <stdexcept>

#include "lookout/perception/wall_prediction.hpp"
#include "lookout/sim/field_checks.hpp"

namespace lookout::perception {

namespace {

// Times are sums of control periods: a track unseen for "exactly" the forget
// time must not be dropped by a rounding error.
constexpr double kTimeTolerance = 1e-9;

}  // namespace

bool humanVisible(const Scan& full_scan, const HumanCircle& human, int index, int min_beams) {
  const int n = static_cast<int>(full_scan.ranges.size());
  if (n == 0) return false;
  const double distance = (human.position - full_scan.sensor_pose.position()).norm();
  if (!(distance <= full_scan.range_max)) return false;
  if (nearestRay(full_scan, bearingInScan(full_scan, human.position)) < 0) return false;
  int beams = 0;
  for (int i = 0; i < static_cast<int>(full_scan.hit_human.size()); ++i) {
    if (full_scan.hit_human[i] == index) ++beams;
  }
  return beams >= min_beams;
}

const sim::FieldListOf<TrackerConfig>& trackerFields() {
  using sim::FieldSource;
  using C = TrackerConfig;
  static const sim::FieldListOf<C> list = [] {
    sim::FieldListOf<C> l("The visible-human tracker: which humans the full scan sees, and what the planner may know "
                          "of them (identity given, position observed, velocity from successive observations).");
    l.integer("min_beams", &C::min_beams, sim::between(1, 100000))
        .means("full-scan rays that must hit a human (whose centre is inside the field of view and range) for it "
               "to be visible");
    l.number("forget_time", &C::forget_time, sim::between(0.0, 600.0)).unitIs("s")
        .means("a track unseen for longer is dropped; until then it is reported with its last estimate; 0: only "
               "the humans in sight");
    l.number("position_noise_stddev", &C::position_noise_stddev, sim::between(0.0, 10.0)).unitIs("m")
        .means("Gaussian noise on each observed coordinate");
    l.number("velocity_smoothing", &C::velocity_smoothing, sim::aboveUpTo(0.0, 1.0))
        .means("weight of the newest finite difference in the velocity estimate (1: no smoothing)");
    l.boolean("alpha_beta", &C::alpha_beta)
        .means("true: each track is an alpha-beta filter (a constant-velocity prediction to the observation, "
               "then position += alpha times the residual, velocity += beta / dt times it), which filters the "
               "position too; false: the position as observed and velocity_smoothing on finite differences");
    l.number("alpha", &C::alpha, sim::aboveUpTo(0.0, 1.0))
        .means("the alpha-beta filter's position gain")
        .from(FieldSource::Lookout, "Kalata's steady-state gains for 0.1 s steps, 0.03 m of observation noise "
                                    "and 1 m/s^2 of walking acceleration (tracking index 0.33)");
    l.number("beta", &C::beta, sim::aboveUpTo(0.0, 2.0))
        .means("the alpha-beta filter's velocity gain")
        .from(FieldSource::Lookout, "as alpha");
    l.relation("beta", "must be below 4 - 2 alpha (a stable filter)",
               [](const C& c) { return c.beta < 4.0 - 2.0 * c.alpha; });
    l.number("prediction_horizon", &C::prediction_horizon, sim::between(0.0, 60.0)).unitIs("s")
        .means("length of each track's prediction for the planner (at its estimated velocity, turning along walls: predict_along_walls); 0: the current pose only");
    l.number("prediction_dt", &C::prediction_dt, sim::between(0.001, 10.0)).unitIs("s")
        .means("time between the predicted poses");
    // Each track's prediction is this many poses, every control cycle.
    l.relation("prediction_horizon", "must be at most 1000 prediction_dt steps",
               [](const C& c) { return c.prediction_horizon / c.prediction_dt <= 1000.0; });
    l.number("unseen_uncertainty_rate", &C::unseen_uncertainty_rate, sim::between(0.0, 10.0)).unitIs("m/s")
        .means("how fast the uncertainty of a track grows while it is unseen (the planner keeps that much more "
               "room around the predicted person): a person out of view may turn or change pace")
        .from(FieldSource::Lookout, "an engineering value, not tuned: a walker who turns or changes pace "
                                    "drifts from a constant-velocity prediction at a fraction of a metre per "
                                    "second");
    l.boolean("predict_along_walls", &C::predict_along_walls)
        .means("the prediction turns along a wall it runs into, at the person's speed, and stops when it meets "
               "one nearly head-on; false: a straight line at the estimated velocity, through walls");
    l.number("wall_margin", &C::wall_margin, sim::between(0.0, 10.0)).unitIs("m")
        .means("the prediction turns when the person's centre comes within their radius plus this of a wall")
        .from(FieldSource::Lookout, "set once, not tuned: people walk about a hand's breadth off walls");
    return l;
  }();
  return list;
}

HumanTracker::HumanTracker(const TrackerConfig& config, const sim::DistanceField* field)
    : config_(config), field_(field) {
  sim::checkFields(trackerFields(), config, "tracker.");
}

std::vector<TrackedHuman> HumanTracker::update(double time, const Scan& full_scan,
                                               const std::vector<HumanCircle>& humans, sim::Rng& rng) {
  if (!std::isfinite(time)) throw std::invalid_argument("HumanTracker::update: time must be finite");
  std::map<int, bool> seen_now;
  for (int index = 0; index < static_cast<int>(humans.size()); ++index) {
    const HumanCircle& human = humans[index];
    if (!humanVisible(full_scan, human, index, config_.min_beams)) continue;

    // The observation, with optional noise.
    Vec2 observed = human.position;
    if (config_.position_noise_stddev > 0.0) {
      observed.x() += rng.normal(0.0, config_.position_noise_stddev);
      observed.y() += rng.normal(0.0, config_.position_noise_stddev);
    }

    // A new track, or a finite difference against the last observation.
    auto found = tracks_.find(human.id);
    if (found == tracks_.end() || time - found->second.last_seen > config_.forget_time + kTimeTolerance) {
      Track track;
      track.position = observed;
      track.radius = human.radius;
      track.last_seen = time;
      tracks_[human.id] = track;
    } else {
      Track& track = found->second;
      const double dt = time - track.last_seen;
      Vec2 estimate = observed;
      if (dt > 0.0) {
        const Vec2 difference = (observed - track.position) / dt;
        if (!track.has_velocity) {
          track.velocity = difference;
        } else if (config_.alpha_beta) {
          const Vec2 predicted = track.position + dt * track.velocity;
          const Vec2 residual = observed - predicted;
          estimate = predicted + config_.alpha * residual;
          track.velocity += (config_.beta / dt) * residual;
        } else {
          track.velocity += config_.velocity_smoothing * (difference - track.velocity);
        }
        track.has_velocity = true;
        if (track.velocity.norm() > 1e-3) track.yaw = std::atan2(track.velocity.y(), track.velocity.x());
      }
      track.position = estimate;
      track.radius = human.radius;
      track.last_seen = time;
    }
    seen_now[human.id] = true;
  }

  // Forget the tracks unseen for too long, report the others.
  std::vector<TrackedHuman> out;
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    if (time - it->second.last_seen > config_.forget_time + kTimeTolerance) {
      it = tracks_.erase(it);
      continue;
    }
    out.push_back(report(it->first, it->second, time, seen_now.count(it->first) > 0));
    ++it;
  }
  return out;
}

TrackedHuman HumanTracker::report(int id, const Track& track, double time, bool visible) const {
  TrackedHuman h;
  h.id = id;
  h.position = track.position;
  h.velocity = track.velocity;
  h.radius = track.radius;
  h.visible = visible;
  h.time_since_seen = visible ? 0.0 : time - track.last_seen;
  h.uncertainty = config_.unseen_uncertainty_rate * h.time_since_seen;
  h.prediction_dt = config_.prediction_dt;
  // Poses at now, now + dt, ... now + horizon, walked on from the last
  // observation at the estimated velocity (turning along walls with a field).
  const int steps = static_cast<int>(std::floor(config_.prediction_horizon / config_.prediction_dt + 1e-9));
  const WallPredictionInput walk{track.position, track.velocity, track.yaw, track.radius, config_.wall_margin};
  h.prediction = predictAlongWalls(walk, config_.predict_along_walls ? field_ : nullptr, h.time_since_seen,
                                   config_.prediction_dt, steps);
  return h;
}

}  // namespace lookout::perception
