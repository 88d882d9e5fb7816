// summary.json and the one-line summary (see metrics.hpp). The keys that
// the sweep tables and the README name keep their names; the newer ones
// follow them. Numbers are rounded so that a time that took 2,640 steps of
// 0.01 s reads 26.4, not 26.400000000000002: the physics resolves nothing
// finer than a micrometre or a microsecond.

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "lookout/scenarios/metrics.hpp"
#include "lookout/scenarios/version.hpp"
#include "lookout/sim/text_file.hpp"

namespace lookout::scenarios {

namespace {

using nlohmann::ordered_json;

// Rounded to 1e-digits; infinity (nothing measured) as null.
ordered_json number(double value, int digits = 6) {
  if (!std::isfinite(value)) return ordered_json(nullptr);
  const double scale = std::pow(10.0, digits);
  const double rounded = std::round(value * scale) / scale;
  return ordered_json(rounded == 0.0 ? 0.0 : rounded);  // no -0
}

ordered_json sighting(const Sighting& s) {
  if (!s.happened) return ordered_json(nullptr);
  return {{"time_s", number(s.time_s)},
          {"distance_m", number(s.distance_m)},
          {"time_to_collision_s", number(s.time_to_collision_s)},
          {"robot_speed", number(s.robot_speed)}};
}

ordered_json human(const HumanMetrics& h) {
  ordered_json j;
  j["name"] = h.name;
  j["radius_m"] = number(h.radius);
  j["min_human_distance_m"] = number(h.min_distance_m);
  j["min_human_clearance_m"] = number(h.min_clearance_m);
  j["closest_time_s"] = number(std::isfinite(h.min_distance_m) ? h.closest_time_s : INFINITY);
  j["first_seen_distance_m"] = number(h.robot_saw.happened ? h.robot_saw.distance_m : INFINITY);
  j["first_seen_time_s"] = number(h.robot_saw.happened ? h.robot_saw.time_s : INFINITY);
  j["min_time_to_collision_s"] = number(h.min_time_to_collision_s);
  j["first_seen"] = sighting(h.robot_saw);
  j["first_sees_robot"] = sighting(h.person_saw);
  j["time_first_seen_to_closest_s"] = number(h.robot_saw.happened ? h.closest_time_s - h.robot_saw.time_s : INFINITY);
  j["time_first_sees_robot_to_closest_s"] =
      number(h.person_saw.happened ? h.closest_time_s - h.person_saw.time_s : INFINITY);
  j["intimate_space_intrusions"] = h.intimate_intrusions;
  j["personal_space_intrusions"] = h.personal_intrusions;
  j["social_space_intrusions"] = h.social_intrusions;
  j["robot_on_person_collisions"] = h.robot_on_person_collisions;
  j["person_on_robot_collisions"] = h.person_on_robot_collisions;
  j["robot_on_person_contact_steps"] = h.robot_on_person_contact_steps;
  j["person_on_robot_contact_steps"] = h.person_on_robot_contact_steps;
  j["social_force_m_s"] = number(h.social_force_m_s);
  j["social_work_j_kg"] = number(h.social_work);
  return j;
}

}  // namespace

std::string summaryJson(const Summary& s) {
  ordered_json j;
  j["schema_version"] = kSummarySchemaVersion;
  j["lookout_version"] = lookoutVersion();
  j["git_commit"] = lookoutGitCommit();
  j["scenario"] = s.scenario;
  j["scenario_hash"] = s.scenario_hash;
  j["planner"] = s.planner;
  j["seed"] = s.seed;
  j["canonical"] = s.canonical;
  j["end_reason"] = endReasonName(s.end_reason);
  j["reached_goal"] = s.reached_goal;
  j["time_to_goal_s"] = number(s.time_to_goal_s);
  j["path_length_m"] = number(s.path_length_m);
  j["min_human_distance_m"] = number(s.min_human_distance_m);
  j["min_human_clearance_m"] = number(s.min_human_clearance_m);
  ordered_json humans = ordered_json::array();
  for (const auto& h : s.humans) humans.push_back(human(h));
  j["humans"] = humans;
  j["collisions_human"] = s.contacts.robot_human;
  j["collisions_static"] = s.contacts.robot_wall;
  j["contacts_human_wall"] = s.contacts.human_wall;
  j["contacts_human_human"] = s.contacts.human_human;
  j["mean_speed"] = number(s.mean_speed);
  j["max_speed"] = number(s.max_speed);
  j["time_fraction_clearance_under_0_45m"] = number(s.time_fraction_clearance_under_0_45m);
  j["time_fraction_clearance_under_1_2m"] = number(s.time_fraction_clearance_under_1_2m);
  j["min_first_seen_distance_m"] = number(s.min_first_seen_distance_m);
  j["time_fraction_pass_through"] = number(s.time_fraction_pass_through);
  j["steps"] = s.steps;
  j["sim_time_s"] = number(s.sim_time_s);
  j["wall_time_s"] = number(s.wall_time_s, 3);
  j["planner_failures"] = s.planner_failures;
  j["planner_ms_median"] = number(s.planner_ms_median, 3);
  j["planner_ms_p99"] = number(s.planner_ms_p99, 3);

  j["min_time_to_collision_s"] = number(s.min_time_to_collision_s);
  j["min_first_seen_time_to_collision_s"] = number(s.min_first_seen_time_to_collision_s);
  j["min_first_sees_robot_distance_m"] = number(s.min_first_sees_robot_distance_m);
  j["min_first_sees_robot_time_to_collision_s"] = number(s.min_first_sees_robot_time_to_collision_s);
  j["min_time_first_seen_to_closest_s"] = number(s.min_time_first_seen_to_closest_s);
  j["avg_closest_human_distance_m"] = number(s.avg_closest_human_distance_m);
  j["max_closest_human_distance_m"] = number(s.max_closest_human_distance_m);
  j["time_fraction_intimate"] = number(s.time_fraction_intimate);
  j["time_fraction_personal"] = number(s.time_fraction_personal);
  j["time_fraction_social"] = number(s.time_fraction_social);
  j["intimate_space_intrusions"] = s.intimate_space_intrusions;
  j["personal_space_intrusions"] = s.personal_space_intrusions;
  j["social_space_intrusions"] = s.social_space_intrusions;
  j["robot_on_person_collisions"] = s.robot_on_person_collisions;
  j["person_on_robot_collisions"] = s.person_on_robot_collisions;
  j["robot_on_person_contact_steps"] = s.robot_on_person_contact_steps;
  j["person_on_robot_contact_steps"] = s.person_on_robot_contact_steps;
  j["shortest_path_length_m"] = number(s.shortest_path_length_m);
  j["path_length_ratio"] = number(s.path_length_ratio);
  j["cumulative_heading_change_rad"] = number(s.cumulative_heading_change_rad);
  j["path_irregularity_rad_m"] = number(s.path_irregularity_rad_m);
  j["mean_acceleration_m_s2"] = number(s.mean_acceleration_m_s2);
  j["mean_jerk_m_s3"] = number(s.mean_jerk_m_s3);
  j["time_not_moving_s"] = number(s.time_not_moving_s);
  j["final_distance_to_goal_m"] = number(s.final_distance_to_goal_m);
  j["social_force_on_humans_m_s"] = number(s.social_force_on_humans_m_s);
  j["social_work_on_humans_j_kg"] = number(s.social_work_on_humans);
  j["files"] = s.files;
  return j.dump(2) + "\n";
}

void writeSummaryJson(const Summary& s, const std::string& path) { sim::writeTextFile(path, summaryJson(s)); }

std::string summaryLine(const Summary& s) {
  char buffer[512];
  char time[32];
  std::snprintf(time, sizeof(time), "%.2f", s.time_to_goal_s);
  const std::string outcome = s.reached_goal ? std::string("reached the goal in ") + time + " s"
                                             : std::string("did not reach the goal (") + endReasonName(s.end_reason) + ")";
  std::string distance = "no humans";
  if (std::isfinite(s.min_human_distance_m)) {
    std::snprintf(buffer, sizeof(buffer), "min human distance %.2f m (clearance %.2f m)", s.min_human_distance_m,
                  s.min_human_clearance_m);
    distance = buffer;
  } else if (!s.humans.empty()) {
    distance = std::to_string(s.humans.size()) + (s.humans.size() == 1 ? " human" : " humans") + ", never measured";
  }
  std::snprintf(buffer, sizeof(buffer), "%s [%s, seed %llu%s]: %s, path %.2f m, %s, collisions %d human / %d static, %.0fx real time",
                s.scenario.c_str(), s.planner.c_str(), s.seed, s.canonical ? ", canonical" : "", outcome.c_str(),
                s.path_length_m, distance.c_str(), s.contacts.robot_human, s.contacts.robot_wall,
                s.wall_time_s > 0.0 ? s.sim_time_s / s.wall_time_s : 0.0);
  return buffer;
}

}  // namespace lookout::scenarios
