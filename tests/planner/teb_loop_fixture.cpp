// The closed loop of teb_loop_fixture.hpp.

#include "teb_loop_fixture.hpp"

#include <cmath>

#include "lookout/planner/polyline.hpp"
#include "lookout/sim/diff_drive.hpp"

namespace lookout::planner::testing {

namespace {

// The global path from its point nearest the robot on, as the episode gives it.
std::vector<Vec2> pathAhead(const std::vector<Vec2>& path, const Vec2& robot) {
  std::size_t nearest = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if ((path[i] - robot).squaredNorm() < (path[nearest] - robot).squaredNorm()) nearest = i;
  }
  return std::vector<Vec2>(path.begin() + static_cast<long>(nearest), path.end());
}

}  // namespace

LoopResult runClosedLoop(LocalPlanner& planner, const LoopSetup& setup) {
  LoopResult result;
  sim::DiffDrive drive;
  Pose2 pose = setup.start;
  const double dt = 0.01;
  const int steps_per_control = 10;
  const int steps = static_cast<int>(std::lround(setup.time_limit / dt));
  for (int i = 0; i <= steps; ++i) {
    const double t = i * dt;
    std::vector<Vec2> humans;
    for (const PlannedHuman& h : setup.humans) humans.push_back(h.position + h.velocity * t);
    result.samples.push_back({t, pose, drive.applied().v, humans});

    if (i % steps_per_control == 0) {
      const double to_goal = (pose.position() - setup.goal).norm();
      if (to_goal < setup.goal_tolerance && std::abs(drive.applied().v) < 0.02) {
        result.arrival_time = t;
        break;
      }
      LocalPlannerInput input;
      input.time = t;
      input.robot = {pose, drive.applied()};
      input.goal = {setup.goal.x(), setup.goal.y(), 0.0};
      const std::vector<Vec2> ahead = pathAhead(setup.path, pose.position());
      input.global_path = &ahead;
      input.field = setup.field;
      for (std::size_t k = 0; k < setup.humans.size(); ++k) {
        PlannedHuman h = setup.humans[k];
        h.position = humans[k];
        input.humans.push_back(h);
      }
      input.invisible_humans = setup.invisible_humans;
      if (t < setup.passage_until) input.passage.kind = setup.passage;
      LocalPlannerOutput out = planner.plan(input);
      if (!out.ok) ++result.failures;
      drive.command(out.command);
      result.outputs.push_back(std::move(out));
    }
    // The unicycle over one step, at the applied twist (midpoint heading).
    const sim::Twist twist = drive.step(dt);
    const double mid = pose.yaw + 0.5 * twist.w * dt;
    pose.x += twist.v * dt * std::cos(mid);
    pose.y += twist.v * dt * std::sin(mid);
    pose.yaw = sim::wrapAngle(pose.yaw + twist.w * dt);
  }
  return result;
}

sim::OccupancyGrid boxWorld(double width, double height, const std::vector<Box>& boxes) {
  const double res = 0.05;
  const int w = static_cast<int>(std::lround(width / res));
  const int h = static_cast<int>(std::lround(height / res));
  sim::OccupancyGrid grid(w, h, res, Vec2::Zero(), sim::Cell::Free);
  for (int cx = 0; cx < w; ++cx) {
    grid.set(cx, 0, sim::Cell::Occupied);
    grid.set(cx, h - 1, sim::Cell::Occupied);
  }
  for (int cy = 0; cy < h; ++cy) {
    grid.set(0, cy, sim::Cell::Occupied);
    grid.set(w - 1, cy, sim::Cell::Occupied);
  }
  for (const Box& b : boxes) {
    // Cells whose square lies inside the box.
    for (int cy = static_cast<int>(std::lround(b.y0 / res)); cy < static_cast<int>(std::lround(b.y1 / res)); ++cy) {
      for (int cx = static_cast<int>(std::lround(b.x0 / res)); cx < static_cast<int>(std::lround(b.x1 / res)); ++cx) {
        if (grid.inBounds(cx, cy)) grid.set(cx, cy, sim::Cell::Occupied);
      }
    }
  }
  return grid;
}

std::vector<Vec2> straightPath(const Vec2& a, const Vec2& b) { return resamplePolyline({a, b}, 0.1); }

}  // namespace lookout::planner::testing
