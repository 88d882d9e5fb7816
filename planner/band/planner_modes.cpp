// Mode switching with the hold after the last passage detection.

#include "lookout/planner/band/planner_modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lookout::planner {

const char* plannerModeName(PlannerMode mode) {
  switch (mode) {
    case PlannerMode::Normal: return "normal";
    case PlannerMode::PassThrough: return "pass_through";
    case PlannerMode::ApproachingGoal: return "approaching_goal";
  }
  return "normal";
}

double passThroughSpeed(const ModeConfig& config, double distance) {
  const double beyond = distance - config.pass_through_distance;
  if (!(beyond > 0.0)) return config.pass_through_speed;
  return std::sqrt(config.pass_through_speed * config.pass_through_speed + 2.0 * config.pass_through_braking * beyond);
}

sim::DiffDriveLimits limitsInMode(PlannerMode mode, const sim::DiffDriveLimits& robot, const ModeConfig& config,
                                  double distance) {
  sim::DiffDriveLimits limits = robot;
  if (mode == PlannerMode::PassThrough) {
    limits.max_forward = std::min(limits.max_forward, passThroughSpeed(config, distance));
  }
  return limits;
}

PlannerMode ModeSwitcher::update(double time, const perception::Passage& passage,
                                 const std::vector<perception::InvisibleHuman>& invisible_humans,
                                 double distance_to_goal) {
  if (last_time_ && time < *last_time_) passage_points_.clear();  // a new episode
  if (passage.kind != perception::PassageKind::None) {
    // Where a person may step out: the passage's invisible humans (for a
    // wall passage the one at the wall end; its other base is the wall).
    passage_points_.clear();
    for (int index : passage.humans) {
      if (index >= 0 && index < static_cast<int>(invisible_humans.size())) {
        passage_points_.push_back(invisible_humans[index].position);
      }
    }
    if (passage_points_.empty()) passage_points_.push_back(passage.base_a);
  }
  return update(time, passage.kind, distance_to_goal);
}

double ModeSwitcher::passageDistance(const sim::Vec2& robot) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const sim::Vec2& p : passage_points_) nearest = std::min(nearest, (p - robot).norm());
  return nearest;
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
