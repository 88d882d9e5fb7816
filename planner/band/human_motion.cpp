// Piecewise-linear human prediction.

#include "lookout/planner/band/human_motion.hpp"

#include <algorithm>
#include <cmath>

namespace lookout::planner {

HumanMotion::HumanMotion(const PlannedHuman& human)
    : position_(human.position), velocity_(human.velocity), radius_(human.radius) {
  // Only a prediction with increasing times is used.
  bool usable = human.prediction.size() >= 2;
  for (std::size_t i = 1; usable && i < human.prediction.size(); ++i) {
    usable = human.prediction[i].t > human.prediction[i - 1].t;
  }
  if (!usable) return;
  prediction_ = human.prediction;
  const double dt = prediction_[1].t - prediction_[0].t;
  bool uniform = true;
  for (std::size_t i = 2; uniform && i < prediction_.size(); ++i) {
    const double expected = prediction_[0].t + static_cast<double>(i) * dt;
    uniform = std::abs(prediction_[i].t - expected) <= 1e-9 * std::max(1.0, std::abs(expected));
  }
  if (uniform) knot_dt_ = dt;
}

int HumanMotion::segmentAt(double t) const {
  if (prediction_.empty()) return -1;
  // The segment [i, i + 1] with i + 1 the first knot after t (the first and
  // last segments extend beyond): i is the largest index in [0, n - 2] with
  // i == 0 or knot i's time <= t.
  const int last = static_cast<int>(prediction_.size()) - 2;
  if (knot_dt_ > 0.0) {
    // Uniform knots: guess, then step to the exact answer, so that the index
    // is the one the search below would give.
    const double guess = std::floor((t - prediction_[0].t) / knot_dt_);
    int i = guess <= 0.0 ? 0 : (guess >= last ? last : static_cast<int>(guess));
    while (i < last && prediction_[i + 1].t <= t) ++i;
    while (i > 0 && prediction_[i].t > t) --i;
    return i;
  }
  const auto after = std::upper_bound(prediction_.begin() + 1, prediction_.end() - 1, t,
                                      [](double value, const TimedPose& p) { return value < p.t; });
  return static_cast<int>(after - prediction_.begin()) - 1;
}

HumanMotion::Sample HumanMotion::sampleOn(int i, double t) const {
  if (i < 0) return {position_ + velocity_ * t, velocity_};
  const TimedPose& a = prediction_[i];
  const TimedPose& b = prediction_[i + 1];
  const Vec2 v = (b.pose.position() - a.pose.position()) / (b.t - a.t);
  return {a.pose.position() + v * (t - a.t), v};
}

HumanMotion::Sample HumanMotion::sample(double t) const { return sampleOn(segmentAt(t), t); }

void HumanMotion::sampleAll(const double* times, int n, Sample* out) const {
  if (prediction_.empty()) {  // constant velocity: sampleOn(-1, t)
    for (int k = 0; k < n; ++k) out[k] = {position_ + velocity_ * times[k], velocity_};
    return;
  }
  // The segment walked forward while the times do not go back (a band's
  // do not), each segment's velocity worked out once: the same segments and
  // values as sampleOn(segmentAt(t), t) at each time.
  const int last = static_cast<int>(prediction_.size()) - 2;
  int i = -1;
  Vec2 v = Vec2::Zero();
  for (int k = 0; k < n; ++k) {
    const double t = times[k];
    int j = i;
    if (j < 0 || t < times[k - 1]) {
      j = segmentAt(t);
    } else {
      while (j < last && prediction_[j + 1].t <= t) ++j;
    }
    const TimedPose& a = prediction_[j];
    if (j != i) {
      const TimedPose& b = prediction_[j + 1];
      v = (b.pose.position() - a.pose.position()) / (b.t - a.t);
      i = j;
    }
    out[k] = {a.pose.position() + v * (t - a.t), v};
  }
}

Vec2 HumanMotion::velocity(double t) const { return sampleOn(segmentAt(t), t).velocity; }

Vec2 HumanMotion::position(double t) const { return sampleOn(segmentAt(t), t).position; }

std::optional<Vec2> HumanMotion::facing(double min_speed) const {
  const Vec2 v = velocity(0.0);
  const double speed = v.norm();
  if (!(speed >= min_speed) || !(speed > 0.0)) return std::nullopt;
  return Vec2(v / speed);
}

HumanMotion::Extent HumanMotion::extent(double t_end) const {
  // Linear between knots, so the extremes are at 0, t_end and the knots
  // between; each segment's speed is its velocity's norm.
  const double end = std::max(t_end, 0.0);
  const Sample first = sample(0.0);
  const Sample final = sample(end);
  Extent e{first.position.cwiseMin(final.position), first.position.cwiseMax(final.position),
           std::max(first.velocity.norm(), final.velocity.norm())};
  for (std::size_t i = 0; i < prediction_.size(); ++i) {
    const TimedPose& knot = prediction_[i];
    if (knot.t <= 0.0 || knot.t >= end) continue;
    e.low = e.low.cwiseMin(knot.pose.position());
    e.high = e.high.cwiseMax(knot.pose.position());
    if (i + 1 < prediction_.size()) {
      e.max_speed = std::max(e.max_speed, sampleOn(static_cast<int>(i), knot.t).velocity.norm());
    }
  }
  return e;
}

}  // namespace lookout::planner
