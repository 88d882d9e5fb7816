// Piecewise-linear human prediction.

#include "planner/band/human_motion.hpp"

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
  if (usable) prediction_ = human.prediction;
}

int HumanMotion::segmentAt(double t) const {
  if (prediction_.empty()) return -1;
  // The first knot after t ends the segment (the last segment extends beyond).
  const auto after = std::upper_bound(prediction_.begin() + 1, prediction_.end() - 1, t,
                                      [](double value, const TimedPose& p) { return value < p.t; });
  return static_cast<int>(after - prediction_.begin()) - 1;
}

Vec2 HumanMotion::velocity(double t) const {
  const int i = segmentAt(t);
  if (i < 0) return velocity_;
  const TimedPose& a = prediction_[i];
  const TimedPose& b = prediction_[i + 1];
  return (b.pose.position() - a.pose.position()) / (b.t - a.t);
}

Vec2 HumanMotion::position(double t) const {
  const int i = segmentAt(t);
  if (i < 0) return position_ + velocity_ * t;
  const TimedPose& a = prediction_[i];
  return a.pose.position() + velocity(t) * (t - a.t);
}

std::optional<Vec2> HumanMotion::facing(double min_speed) const {
  const Vec2 v = velocity(0.0);
  const double speed = v.norm();
  if (!(speed >= min_speed) || !(speed > 0.0)) return std::nullopt;
  return Vec2(v / speed);
}

}  // namespace lookout::planner
