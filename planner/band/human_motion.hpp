#pragma once
// Where a visible human is predicted to be at a time of the plan: along the
// tracker's prediction (piecewise linear, extrapolated at its last velocity)
// or, without one, at constant velocity. Positions are linear in t between
// knots, so the velocity is the exact derivative the cost terms need.

#include <optional>

#include "planner/local_planner.hpp"

namespace lookout::planner {

class HumanMotion {
 public:
  explicit HumanMotion(const PlannedHuman& human);

  Vec2 position(double t) const;
  Vec2 velocity(double t) const;  // d position / dt
  double radius() const { return radius_; }
  // Unit facing direction: the direction of motion, when the human moves at
  // least min_speed; nothing otherwise (a standing human's facing is unknown).
  std::optional<Vec2> facing(double min_speed) const;

 private:
  int segmentAt(double t) const;  // -1: constant velocity from position_

  Vec2 position_;
  Vec2 velocity_;
  double radius_;
  TimedTrajectory prediction_;
};

}  // namespace lookout::planner
