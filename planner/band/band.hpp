#pragma once
// The timed elastic band: robot poses (x, y, yaw) and the time intervals
// between them, from the robot's pose to a local goal on the global path. The
// first pose is the robot's and stays fixed in the solve; the last pose's
// position is the local goal's and stays fixed, its heading is free.
//
// Each cycle the last solution is moved to the new start (warm start), then
// poses are inserted or removed so that every interval stays near dt_ref
// (hysteresis: inserted above dt_ref + h, removed below dt_ref - h).

#include <vector>

#include "lookout/planner/local_planner.hpp"
#include "lookout/sim/diff_drive.hpp"

namespace lookout::planner {

// The band: poses and time intervals from the robot to a local goal. Its
// `planner.teb.band` keys are listed in teb_config_fields.cpp.
struct BandConfig {
  // m along the global path to the local goal (TEB's max_global_plan_lookahead_dist).
  double lookahead = 3.0;
  double dt_ref = 0.3;         // s, the reference time interval between poses
  // s: a pose is inserted above dt_ref + this, removed below dt_ref - this.
  double dt_hysteresis = 0.1;
  int min_poses = 3;
  int max_poses = 60;
  double dt_min = 0.02;           // s, lower bound of every interval in the solve
  // s, upper bound of every interval in the solve: a longer one would let a
  // human slip between two poses unseen by the human terms.
  double dt_max = 0.5;
  // m: a local goal this far from the last band's end starts a fresh band.
  double reinit_distance = 0.6;
  // m: a warm-started band farther than this from the global path is solved
  // alongside a fresh band from the path, and the cheaper one kept.
  double fresh_band_deviation = 1.0;
  // A warm-started band slower than this many times the local path's length
  // at the forward speed in force (a band stuck creeping, its poses bunched
  // at dt_max, after cycles of a person holding it) is solved alongside a
  // fresh band too, and the fresh one kept if it is cheaper and its
  // people's terms cost no more (teb_planner.cpp). 0: never.
  double fresh_band_slowness = 2.0;
  double goal_tolerance = 0.05;   // m: this close to the goal the robot stops
};

struct Band {
  std::vector<Pose2> poses;  // poses[0] the robot, poses.back() the local goal
  std::vector<double> dts;   // dts[k]: s from poses[k] to poses[k + 1]
  std::vector<double> times; // times[k]: s from poses[0] to poses[k] (refreshTimes())

  int size() const { return static_cast<int>(poses.size()); }
  double duration() const;
  void refreshTimes();
  // The poses with their times, headings wrapped.
  TimedTrajectory trajectory() const;
  bool finite() const;
};

// What a fresh band's timing is worked out from.
// The defaults are the robot description's (the PR2); the planner passes
// the limits in force.
struct BandMotion {
  double max_forward = sim::DiffDriveLimits{}.max_forward;     // m/s
  double max_turn = sim::DiffDriveLimits{}.max_turn;           // rad/s
  double max_accel = sim::DiffDriveLimits{}.max_linear_accel;  // m/s^2
  double start_speed = 0.0;  // m/s, the robot's now
  bool end_at_rest = false;  // the band ends at the goal
};

// A fresh band: poses every max_forward * dt_ref metres along `path` (world
// points from the robot towards the local goal), headed along it, the first
// pose the robot's. Intervals from a trapezoidal speed profile along the way
// (accelerating from start_speed, braking to rest if end_at_rest) and the
// turn rate limit, so that a cold start begins near a feasible band.
Band initialBand(const Pose2& start, const std::vector<Vec2>& path, const Vec2& goal,
                 const BandConfig& config, const BandMotion& motion);

// Moves `band` to begin at `start` and end at `goal`: poses the robot has
// passed are dropped (the nearest of the first few becomes the start) and
// the first interval shortened in proportion. False when the band cannot be
// reused (too short, or the goal moved more than reinit_distance): build a
// fresh one.
bool warmStartBand(Band& band, const Pose2& start, const Vec2& goal, const BandConfig& config);

// Inserts and removes poses until every interval is within dt_ref +- dt_hysteresis
// or the pose count is at its bound.
void resizeBand(Band& band, const BandConfig& config);

}  // namespace lookout::planner
