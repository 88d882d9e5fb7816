#include "carrot_planner.hpp"

#include <algorithm>
#include <cmath>

namespace example {

using lookout::planner::LocalPlannerInput;
using lookout::planner::LocalPlannerOutput;
using lookout::sim::Vec2;

CarrotPlanner::CarrotPlanner(const CarrotConfig& config, const lookout::sim::RobotDescription& robot)
    : config_(config), robot_(robot) {}

double CarrotPlanner::speedFactor(const LocalPlannerInput& input) const {
  const Vec2 here = input.robot.pose.position();
  const Vec2 heading(std::cos(input.robot.pose.yaw), std::sin(input.robot.pose.yaw));
  double nearest = config_.caution_range;
  auto consider = [&](const Vec2& where, double radius) {
    const Vec2 offset = where - here;
    const double ahead = offset.dot(heading);
    const double aside = std::abs(heading.x() * offset.y() - heading.y() * offset.x());
    if (ahead <= 0.0 || aside > config_.corridor + radius) return;
    nearest = std::min(nearest, ahead - radius - robot_.radius);
  };
  for (const auto& human : input.humans) consider(human.position, human.radius);
  double factor = std::clamp((nearest - config_.stop_range) / (config_.caution_range - config_.stop_range), 0.0, 1.0);
  // Someone who may step out of a corner ahead: creep past, never stop (a
  // robot that stops for every corner freezes in the first doorway).
  for (const auto& hidden : input.invisible_humans) {
    const Vec2 offset = hidden.position - here;
    if (offset.dot(heading) > 0.0 && offset.norm() < config_.caution_range) factor = std::min(factor, config_.hidden_factor);
  }
  return factor;
}

LocalPlannerOutput CarrotPlanner::plan(const LocalPlannerInput& input) {
  LocalPlannerOutput out;
  const Vec2 here = input.robot.pose.position();
  // The carrot: the first path point at least `lookahead` away, else the goal.
  Vec2 carrot = input.goal.position();
  if (input.global_path != nullptr) {
    for (const Vec2& point : *input.global_path) {
      if ((point - here).norm() >= config_.lookahead) {
        carrot = point;
        break;
      }
    }
  }
  const Vec2 to_carrot = carrot - here;
  const double error = std::remainder(std::atan2(to_carrot.y(), to_carrot.x()) - input.robot.pose.yaw, 2.0 * M_PI);
  const auto& limits = robot_.limits;
  // Turn on the spot when facing away; otherwise drive, slower in turns.
  const double align = std::max(0.0, std::cos(error));
  const double to_goal = (input.goal.position() - here).norm();
  double v = limits.max_forward * align * align * speedFactor(input);
  v = std::min(v, std::sqrt(2.0 * limits.max_linear_accel * to_goal));  // brake to stop at the goal
  out.command.v = v;
  out.command.w = std::clamp(config_.turn_gain * error, -limits.max_turn, limits.max_turn);
  // The plan shown in the video: the carrot's straight line.
  out.trajectory.push_back({input.robot.pose, 0.0});
  out.trajectory.push_back({lookout::sim::Pose2{carrot.x(), carrot.y(), input.robot.pose.yaw}, to_carrot.norm() / std::max(v, 0.1)});
  return out;
}

}  // namespace example
