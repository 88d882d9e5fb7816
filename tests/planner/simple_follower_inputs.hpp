#pragma once
// What the simple follower's tests build their inputs from: the robot, a
// planner input at a pose on a path, a standing person, and the follower
// with going round switched off.

#include <vector>

#include "lookout/planner/simple/simple_follower.hpp"

namespace lookout::planner {

// The paper's PR2: radius 0.34 m, 0.7 m/s, 1.2 rad/s, 0.4 rad/s^2.
inline const sim::RobotDescription kPr2;

// The PR2 on a base that turns up fast (100 rad/s^2), so that only the turn
// rate limit binds.
inline sim::RobotDescription quickTurning() {
  sim::RobotDescription robot;
  robot.limits.max_angular_accel = 100.0;
  return robot;
}

inline LocalPlannerInput inputAt(const Pose2& pose, const std::vector<Vec2>* path) {
  LocalPlannerInput input;
  input.robot.pose = pose;
  input.global_path = path;
  if (path != nullptr && !path->empty())
    input.goal = Pose2{path->back().x(), path->back().y(), 0.0};
  return input;
}

inline PlannedHuman humanAt(double x, double y) {
  PlannedHuman human;
  human.id = 1;
  human.position = Vec2(x, y);
  human.radius = 0.3;
  return human;
}

// The giving-way tests' timings are worked out for a hold of 2 s before the
// robot gives way (yield_after; the default is 1 s).
inline SimpleFollowerConfig heldTwoSeconds() {
  SimpleFollowerConfig config;
  config.yield_after = 2.0;
  return config;
}

// Going round and pulling over switched off (pass_still_speed 0, pull_over
// false), to test the backing away; held 2 s.
inline SimpleFollowerConfig noPassing() {
  SimpleFollowerConfig config = heldTwoSeconds();
  config.pass_still_speed = 0.0;
  config.pull_over = false;
  return config;
}

}  // namespace lookout::planner
