// Mode switching with the hold after the last passage detection.

#include "planner/band/planner_modes.hpp"

namespace lookout::planner {

const char* plannerModeName(PlannerMode mode) {
  switch (mode) {
    case PlannerMode::Normal: return "normal";
    case PlannerMode::PassThrough: return "pass_through";
    case PlannerMode::ApproachingGoal: return "approaching_goal";
  }
  return "normal";
}

PlannerMode ModeSwitcher::update(double time, perception::PassageKind passage,
                                 double distance_to_goal) {
  if (last_time_ && time < *last_time_) last_detection_.reset();
  last_time_ = time;
  if (passage != perception::PassageKind::None) last_detection_ = time;
  if (last_detection_ && time - *last_detection_ <= config_.hold_time) return PlannerMode::PassThrough;
  if (distance_to_goal < config_.approaching_goal_distance) return PlannerMode::ApproachingGoal;
  return PlannerMode::Normal;
}

}  // namespace lookout::planner
