#pragma once
// Where a visible human is predicted to be at a time of the plan: along the
// tracker's prediction (piecewise linear, extrapolated at its last velocity)
// or, without one, at constant velocity. Positions are linear in t between
// knots, so the velocity is the exact derivative the cost terms need.

#include <optional>

#include "lookout/planner/local_planner.hpp"

namespace lookout::planner {

class HumanMotion {
 public:
  explicit HumanMotion(const PlannedHuman& human);

  Vec2 position(double t) const;
  Vec2 velocity(double t) const;  // d position / dt
  // Both at once (one look-up of the prediction's segment); the same values
  // as position(t) and velocity(t), bit for bit.
  struct Sample {
    Vec2 position;
    Vec2 velocity;
  };
  Sample sample(double t) const;
  // sample(times[k]) for k in [0, n), into out: the same values, bit for bit,
  // without a call per sample (BandCache samples every human at every pose).
  void sampleAll(const double* times, int n, Sample* out) const;
  // A box holding every position over [0, t_end], and the largest speed over
  // it: what a cost term needs to know that the human stays out of its reach.
  struct Extent {
    Vec2 low;
    Vec2 high;
    double max_speed = 0.0;
  };
  Extent extent(double t_end) const;
  double radius() const { return radius_; }
  // Unit facing direction: the direction of motion, when the human moves at
  // least min_speed; nothing otherwise (a standing human's facing is unknown).
  std::optional<Vec2> facing(double min_speed) const;

 private:
  int segmentAt(double t) const;  // -1: constant velocity from position_
  Sample sampleOn(int segment, double t) const;

  Vec2 position_;
  Vec2 velocity_;
  double radius_;
  TimedTrajectory prediction_;
  // The knots' spacing when it is uniform from prediction_[0].t (the
  // tracker's predictions are): a first guess of the segment, then checked.
  double knot_dt_ = 0.0;
};

}  // namespace lookout::planner
