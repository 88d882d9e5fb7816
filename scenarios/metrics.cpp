#include "scenarios/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <nlohmann/json.hpp>

#include "sim/text_file.hpp"

namespace lookout::scenarios {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kIntimate = 0.45;  // m, Hall's intimate distance
constexpr double kPersonal = 1.2;   // m, Hall's personal distance

// Finite numbers as they are, infinity (nothing measured) as null.
nlohmann::json number(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = q * (values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(values.size() - 1, lo + 1);
  return values[lo] + (values[hi] - values[lo]) * (rank - lo);
}
}  // namespace

const char* endReasonName(EndReason reason) {
  switch (reason) {
    case EndReason::Goal: return "goal";
    case EndReason::TimeLimit: return "time_limit";
    case EndReason::Collision: return "collision";
    case EndReason::NoPath: return "no_path";
  }
  return "time_limit";
}

MetricsRecorder::MetricsRecorder(std::vector<std::string> human_names, double robot_radius,
                                 std::vector<double> human_radii)
    : human_radii_(std::move(human_radii)), robot_radius_(robot_radius) {
  for (auto& name : human_names) humans_.push_back({std::move(name), kInf, kInf, kInf, kInf});
}

void MetricsRecorder::physicsStep(double dt, const sim::Vec2& robot, double speed,
                                  const std::vector<sim::Vec2>& humans) {
  if (has_last_) path_length_ += (robot - last_robot_).norm();
  last_robot_ = robot;
  has_last_ = true;
  time_ += dt;
  speed_integral_ += std::abs(speed) * dt;
  max_speed_ = std::max(max_speed_, std::abs(speed));

  double clearance = kInf;
  for (size_t i = 0; i < humans.size(); ++i) {
    const double distance = (humans[i] - robot).norm();
    const double surface = distance - robot_radius_ - human_radii_[i];
    humans_[i].min_distance_m = std::min(humans_[i].min_distance_m, distance);
    humans_[i].min_clearance_m = std::min(humans_[i].min_clearance_m, surface);
    clearance = std::min(clearance, surface);
  }
  if (clearance < kIntimate) time_under_intimate_ += dt;
  if (clearance < kPersonal) time_under_personal_ += dt;
}

void MetricsRecorder::controlStep(const StepRecord& record) {
  ++steps_;
  if (!record.planner_ok) ++planner_failures_;
  if (record.mode == planner::PlannerMode::PassThrough) ++pass_through_steps_;
  for (size_t i = 0; i < record.humans.size() && i < humans_.size(); ++i) {
    HumanMetrics& h = humans_[i];
    if (!record.humans[i].visible || std::isfinite(h.first_seen_distance_m)) continue;
    h.first_seen_distance_m = (record.humans[i].position - record.robot.position()).norm();
    h.first_seen_time_s = record.time;
  }
  planner_ms_.push_back(record.planner_ms);
}

Summary MetricsRecorder::finish(const EpisodeEnd& end, const sim::ContactCounts& contacts,
                                bool reached_goal) const {
  Summary s;
  s.end_reason = end.reason;
  s.reached_goal = reached_goal;
  s.time_to_goal_s = reached_goal ? end.time : kInf;
  s.path_length_m = path_length_;
  s.humans = humans_;
  s.min_human_distance_m = kInf;
  s.min_human_clearance_m = kInf;
  s.min_first_seen_distance_m = kInf;
  for (const auto& h : humans_) {
    s.min_human_distance_m = std::min(s.min_human_distance_m, h.min_distance_m);
    s.min_human_clearance_m = std::min(s.min_human_clearance_m, h.min_clearance_m);
    s.min_first_seen_distance_m = std::min(s.min_first_seen_distance_m, h.first_seen_distance_m);
  }
  s.contacts = contacts;
  s.mean_speed = time_ > 0.0 ? speed_integral_ / time_ : 0.0;
  s.max_speed = max_speed_;
  s.time_fraction_clearance_under_0_45m = time_ > 0.0 ? time_under_intimate_ / time_ : 0.0;
  s.time_fraction_clearance_under_1_2m = time_ > 0.0 ? time_under_personal_ / time_ : 0.0;
  s.steps = steps_;
  s.sim_time_s = end.time;
  s.planner_failures = planner_failures_;
  s.time_fraction_pass_through = steps_ > 0 ? static_cast<double>(pass_through_steps_) / steps_ : 0.0;
  s.planner_ms_median = percentile(planner_ms_, 0.5);
  s.planner_ms_p99 = percentile(planner_ms_, 0.99);
  return s;
}

void writeSummaryJson(const Summary& s, const std::string& path) {
  nlohmann::json j;
  j["scenario"] = s.scenario;
  j["planner"] = s.planner;
  j["seed"] = s.seed;
  j["canonical"] = s.canonical;
  j["end_reason"] = endReasonName(s.end_reason);
  j["reached_goal"] = s.reached_goal;
  j["time_to_goal_s"] = number(s.time_to_goal_s);
  j["path_length_m"] = s.path_length_m;
  j["min_human_distance_m"] = number(s.min_human_distance_m);
  j["min_human_clearance_m"] = number(s.min_human_clearance_m);
  nlohmann::json humans = nlohmann::json::array();
  for (const auto& h : s.humans) {
    humans.push_back({{"name", h.name},
                      {"min_human_distance_m", number(h.min_distance_m)},
                      {"min_human_clearance_m", number(h.min_clearance_m)},
                      {"first_seen_distance_m", number(h.first_seen_distance_m)},
                      {"first_seen_time_s", number(h.first_seen_time_s)}});
  }
  j["humans"] = humans;
  j["collisions_human"] = s.contacts.robot_human;
  j["collisions_static"] = s.contacts.robot_wall;
  j["contacts_human_wall"] = s.contacts.human_wall;
  j["contacts_human_human"] = s.contacts.human_human;
  j["mean_speed"] = s.mean_speed;
  j["max_speed"] = s.max_speed;
  j["time_fraction_clearance_under_0_45m"] = s.time_fraction_clearance_under_0_45m;
  j["time_fraction_clearance_under_1_2m"] = s.time_fraction_clearance_under_1_2m;
  j["min_first_seen_distance_m"] = number(s.min_first_seen_distance_m);
  j["time_fraction_pass_through"] = s.time_fraction_pass_through;
  j["steps"] = s.steps;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = s.wall_time_s;
  j["planner_failures"] = s.planner_failures;
  j["planner_ms_median"] = s.planner_ms_median;
  j["planner_ms_p99"] = s.planner_ms_p99;

  sim::writeTextFile(path, j.dump(2) + "\n");
}

std::string summaryLine(const Summary& s) {
  char buffer[512];
  const std::string outcome =
      s.reached_goal ? "reached the goal in " + std::to_string(s.time_to_goal_s).substr(0, 5) + " s"
                     : std::string("did not reach the goal (") + endReasonName(s.end_reason) + ")";
  std::string distance = "no humans";
  if (std::isfinite(s.min_human_distance_m)) {
    std::snprintf(buffer, sizeof(buffer), "min human distance %.2f m (clearance %.2f m)",
                  s.min_human_distance_m, s.min_human_clearance_m);
    distance = buffer;
  }
  std::snprintf(buffer, sizeof(buffer), "%s [%s, seed %llu%s]: %s, path %.2f m, %s, collisions %d human / %d static, %.0fx real time",
                s.scenario.c_str(), s.planner.c_str(), s.seed, s.canonical ? ", canonical" : "", outcome.c_str(), s.path_length_m,
                distance.c_str(), s.contacts.robot_human, s.contacts.robot_wall,
                s.wall_time_s > 0.0 ? s.sim_time_s / s.wall_time_s : 0.0);
  return buffer;
}

}  // namespace lookout::scenarios
