#pragma once
// The run's measurements, under the names of ../shared/DESIGN.md. Distances
// to humans are sampled at every physics step (not only at control steps) so
// that the minimum is not missed between two records.

#include <string>
#include <vector>

#include "scenarios/episode_observer.hpp"
#include "sim/world.hpp"

namespace lookout::scenarios {

struct HumanMetrics {
  std::string name;
  double min_distance_m = 0.0;   // centre to centre; infinity when never measured
  double min_clearance_m = 0.0;  // surface to surface
  // The robot's first sight of the human (the tracker saw it at a control
  // step): the centre distance and the time then; infinity when never seen.
  double first_seen_distance_m = 0.0;
  double first_seen_time_s = 0.0;
};

struct Summary {
  std::string scenario;
  std::string planner;
  unsigned long long seed = 0;
  bool canonical = false;  // run as written, without the variation drawn from the seed
  EndReason end_reason = EndReason::TimeLimit;
  bool reached_goal = false;
  double time_to_goal_s = 0.0;  // meaningful only when reached_goal
  double path_length_m = 0.0;
  double min_human_distance_m = 0.0;   // infinity when there are no humans
  double min_human_clearance_m = 0.0;
  std::vector<HumanMetrics> humans;
  sim::ContactCounts contacts;  // collisions_human = robot_human, collisions_static = robot_wall
  double mean_speed = 0.0;  // m/s, mean |v| over the run
  double max_speed = 0.0;   // m/s
  double time_fraction_clearance_under_0_45m = 0.0;  // Hall's intimate zone
  double time_fraction_clearance_under_1_2m = 0.0;   // Hall's personal zone
  // The closest first sight over the humans seen (how sudden the emergence
  // was); infinity when nobody was seen.
  double min_first_seen_distance_m = 0.0;
  double time_fraction_pass_through = 0.0;  // share of control steps in Pass Through
  int steps = 0;            // recorded control steps
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  int planner_failures = 0;
  double planner_ms_median = 0.0;
  double planner_ms_p99 = 0.0;
};

const char* endReasonName(EndReason reason);

class MetricsRecorder {
 public:
  MetricsRecorder(std::vector<std::string> human_names, double robot_radius, std::vector<double> human_radii);

  // After each physics step.
  void physicsStep(double dt, const sim::Vec2& robot, double speed, const std::vector<sim::Vec2>& humans);
  // At each recorded control step.
  void controlStep(const StepRecord& record);

  Summary finish(const EpisodeEnd& end, const sim::ContactCounts& contacts, bool reached_goal) const;

 private:
  std::vector<HumanMetrics> humans_;
  std::vector<double> human_radii_;
  double robot_radius_;
  sim::Vec2 last_robot_ = sim::Vec2::Zero();
  bool has_last_ = false;
  double path_length_ = 0.0;
  double time_ = 0.0;
  double speed_integral_ = 0.0;
  double max_speed_ = 0.0;
  double time_under_intimate_ = 0.0;
  double time_under_personal_ = 0.0;
  int steps_ = 0;
  int planner_failures_ = 0;
  int pass_through_steps_ = 0;
  std::vector<double> planner_ms_;
};

// summary.json; written to a temporary file and renamed, so that it is whole or absent.
void writeSummaryJson(const Summary& summary, const std::string& path);
std::string summaryLine(const Summary& summary);

}  // namespace lookout::scenarios
