#pragma once
// The run's measurements, under the names of ../shared/DESIGN.md and the
// README's metric table (which maps each onto HuNavSim's and SocNavBench's).
// Distances, contacts, path and forces are sampled at every physics step (not
// only at control steps) so that a minimum is not missed between two
// records; time to collision and the moments of first sight are taken at the
// recorded control steps, so that log.csv shows each of them on its row.
//
// Conventions: a distance is centre to centre, a clearance surface to
// surface (centre distance minus both radii); times in s, speeds in m/s.

#include <string>
#include <vector>

#include "lookout/scenarios/episode_observer.hpp"
#include "lookout/sim/world.hpp"

namespace lookout::scenarios {

// The first moment one side saw the other, at a control step: the centre
// distance, the time to collision and the robot's speed then.
struct Sighting {
  bool happened = false;
  double time_s = 0.0;
  double distance_m = 0.0;
  double time_to_collision_s = 0.0;  // infinity: not on a collision course
  double robot_speed = 0.0;          // m/s, |v|
};

struct HumanMetrics {
  std::string name;
  double radius = 0.3;           // m
  double min_distance_m = 0.0;   // centre to centre; infinity when never measured
  double min_clearance_m = 0.0;  // surface to surface
  double closest_time_s = 0.0;   // when the minimum distance was reached
  double min_time_to_collision_s = 0.0;  // over the control steps; infinity: never on a course
  Sighting robot_saw;    // the robot's tracker saw the person (visible at a control step)
  Sighting person_saw;   // the person saw the robot: its view cone and line of sight (agents/)
  // Entries into each proxemic band's disc, on the clearance: < 0.45, < 1.2, < 3.6 m.
  int intimate_intrusions = 0;
  int personal_intrusions = 0;
  int social_intrusions = 0;
  // Contacts (clearance <= 1 cm), told apart by who moved into whom as the
  // contact began (metrics.cpp): events, and the physics steps in contact.
  int robot_on_person_collisions = 0;
  int person_on_robot_collisions = 0;
  int robot_on_person_contact_steps = 0;
  int person_on_robot_contact_steps = 0;
  double social_force_m_s = 0.0;  // integral of |f| dt of the robot's social force on the person
  double social_work = 0.0;       // integral of |f . v| dt: the work of that force, J/kg (m^2/s^2)
};

struct Summary {
  std::string scenario;
  std::string planner;
  unsigned long long seed = 0;
  bool canonical = false;  // run as written, without the variation drawn from the seed
  std::string scenario_hash;  // FNV-1a of the resolved scenario and its map (resolvedScenarioHash)
  std::vector<std::string> files;  // what the run wrote into its --out folder (apps/)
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

  // Time to collision, the minimum over the control steps and the people.
  double min_time_to_collision_s = 0.0;
  // Surprise, the lowest over the people of each: at the robot's first sight,
  // at the person's first sight of the robot, and the time from the robot's
  // first sight to the closest approach (negative: closest before seen).
  double min_first_seen_time_to_collision_s = 0.0;
  double min_first_sees_robot_distance_m = 0.0;
  double min_first_sees_robot_time_to_collision_s = 0.0;
  double min_time_first_seen_to_closest_s = 0.0;
  // The distance to the closest person: its time average and maximum.
  double avg_closest_human_distance_m = 0.0;
  double max_closest_human_distance_m = 0.0;
  // HuNavSim's bands, on the clearance to the closest person, apart.
  double time_fraction_intimate = 0.0;  // < 0.45 m
  double time_fraction_personal = 0.0;  // 0.45 to 1.2 m
  double time_fraction_social = 0.0;    // 1.2 to 3.6 m
  int intimate_space_intrusions = 0;    // summed over the people
  int personal_space_intrusions = 0;
  int social_space_intrusions = 0;
  int robot_on_person_collisions = 0;
  int person_on_robot_collisions = 0;
  int robot_on_person_contact_steps = 0;
  int person_on_robot_contact_steps = 0;
  // The path.
  double shortest_path_length_m = 0.0;  // the global planner's A* from the start; infinity: none
  double path_length_ratio = 0.0;       // path_length_m / shortest_path_length_m
  double cumulative_heading_change_rad = 0.0;
  double path_irregularity_rad_m = 0.0;  // infinity when the robot did not move
  double mean_acceleration_m_s2 = 0.0;
  double mean_jerk_m_s3 = 0.0;
  double time_not_moving_s = 0.0;
  double final_distance_to_goal_m = 0.0;
  // The robot's social force on the people, summed over them.
  double social_force_on_humans_m_s = 0.0;
  double social_work_on_humans = 0.0;  // J/kg
};

const char* endReasonName(EndReason reason);

// One physics step as the metrics read it.
struct PhysicsHuman {
  sim::Vec2 position = sim::Vec2::Zero();
  sim::Vec2 velocity = sim::Vec2::Zero();
  sim::Vec2 robot_force = sim::Vec2::Zero();  // m/s^2, the robot's term of its social force
};
struct PhysicsSample {
  double dt = 0.0;  // s since the last sample; 0 for the state at the start
  sim::Pose2 robot;
  sim::Vec2 robot_velocity = sim::Vec2::Zero();
  double turn_rate = 0.0;  // rad/s
  std::vector<PhysicsHuman> humans;
};

class MetricsRecorder {
 public:
  MetricsRecorder(std::vector<std::string> human_names, double robot_radius, std::vector<double> human_radii,
                  const sim::Pose2& goal);

  // At the start (dt 0) and after each physics step.
  void physicsStep(const PhysicsSample& sample);
  // At each recorded control step.
  void controlStep(const StepRecord& record);
  // The length of the shortest collision-free path from the start (infinity: none).
  void setShortestPath(double length_m) { shortest_path_ = length_m; }

  Summary finish(const EpisodeEnd& end, const sim::ContactCounts& contacts, bool reached_goal) const;

 private:
  struct HumanTrack {
    bool inside_band[3] = {false, false, false};
    bool in_contact = false;
    bool contact_by_robot = false;  // who began the current contact
    sim::Vec2 last_velocity = sim::Vec2::Zero();
  };
  void contactStep(size_t i, const PhysicsSample& sample, double clearance);

  std::vector<HumanMetrics> humans_;
  std::vector<HumanTrack> tracks_;
  double robot_radius_;
  sim::Pose2 goal_;
  bool has_last_ = false;
  sim::Pose2 last_robot_;
  sim::Vec2 last_velocity_ = sim::Vec2::Zero();
  sim::Vec2 last_acceleration_ = sim::Vec2::Zero();
  bool has_acceleration_ = false;
  double path_length_ = 0.0;
  double heading_change_ = 0.0;
  double velocity_change_ = 0.0;      // sum of |dv|
  double acceleration_change_ = 0.0;  // sum of |da|
  double time_ = 0.0;
  double speed_integral_ = 0.0;
  double max_speed_ = 0.0;
  double time_not_moving_ = 0.0;
  double closest_integral_ = 0.0;
  double closest_max_ = 0.0;
  double time_under_intimate_ = 0.0;
  double time_under_personal_ = 0.0;
  double time_under_social_ = 0.0;
  double shortest_path_ = 0.0;
  bool has_start_ = false;
  sim::Pose2 start_;
  sim::Pose2 last_record_robot_;
  double min_ttc_ = 0.0;
  int steps_ = 0;
  int planner_failures_ = 0;
  int pass_through_steps_ = 0;
  std::vector<double> planner_ms_;
};

// summary.json (summary_json.cpp): its text, and the file, written to a
// temporary file and renamed, so that it is whole or absent. Numbers are
// rounded to what the physics resolves (1e-6 of their unit; wall-clock
// times to 1e-3); infinity (nothing measured) is null.
inline constexpr int kSummarySchemaVersion = 2;
std::string summaryJson(const Summary& summary);
void writeSummaryJson(const Summary& summary, const std::string& path);
std::string summaryLine(const Summary& summary);

}  // namespace lookout::scenarios
