#include "lookout/scenarios/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lookout/scenarios/time_to_collision.hpp"

namespace lookout::scenarios {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// HuNavSim's proxemic bands (after Hall), on the clearance: intimate, personal, social.
constexpr double kBands[3] = {0.45, 1.2, 3.6};  // m
// In contact at a clearance of 1 cm or less: Box2D keeps touching bodies
// within its linear slop (5 mm) of each other; SEAN and HuNavSim take 1 cm.
constexpr double kContact = 0.01;  // m
// SEAN's "not moving", as HuNavSim documents it.
constexpr double kStillSpeed = 0.001;  // m/s
constexpr double kStillTurn = 0.01;    // rad/s

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = q * (values.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(rank));
  const size_t hi = std::min(values.size() - 1, lo + 1);
  return values[lo] + (values[hi] - values[lo]) * (rank - lo);
}

Sighting sightingAt(const StepRecord& record, size_t i) {
  Sighting s;
  s.happened = true;
  s.time_s = record.time;
  s.distance_m = (record.humans[i].position - record.robot.position()).norm();
  s.time_to_collision_s = timeToCollision(record, i);
  s.robot_speed = std::abs(record.twist.v);
  return s;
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
                                 std::vector<double> human_radii, const sim::Pose2& goal)
    : robot_radius_(robot_radius), goal_(goal), shortest_path_(kInf), min_ttc_(kInf) {
  for (size_t i = 0; i < human_names.size(); ++i) {
    HumanMetrics h;
    h.name = std::move(human_names[i]);
    h.radius = human_radii[i];
    h.min_distance_m = kInf;
    h.min_clearance_m = kInf;
    h.min_time_to_collision_s = kInf;
    humans_.push_back(h);
  }
  tracks_.resize(humans_.size());
}

// Who moved into whom, told when a contact begins: along the line of
// centres n (robot to person) the robot closed at v_r . n and the person at
// -v_h . n, with the velocities of the step before (those that brought them
// together). The faster closer ran into the other (a tie is the robot's),
// and every step of that contact counts on its side.
void MetricsRecorder::contactStep(size_t i, const PhysicsSample& sample, double clearance) {
  HumanMetrics& h = humans_[i];
  HumanTrack& track = tracks_[i];
  const bool touching = clearance <= kContact;
  if (touching && !track.in_contact) {
    const sim::Vec2 offset = sample.humans[i].position - sample.robot.position();
    const sim::Vec2 n = offset.norm() > 0.0 ? sim::Vec2(offset.normalized()) : sim::Vec2(1.0, 0.0);
    track.contact_by_robot = last_velocity_.dot(n) >= -track.last_velocity.dot(n);
    (track.contact_by_robot ? h.robot_on_person_collisions : h.person_on_robot_collisions) += 1;
  }
  if (touching) (track.contact_by_robot ? h.robot_on_person_contact_steps : h.person_on_robot_contact_steps) += 1;
  track.in_contact = touching;
  track.last_velocity = sample.humans[i].velocity;
}

void MetricsRecorder::physicsStep(const PhysicsSample& sample) {
  const double dt = sample.dt;
  const sim::Vec2 robot = sample.robot.position();
  const double speed = sample.robot_velocity.norm();
  if (has_last_) {
    path_length_ += (robot - last_robot_.position()).norm();
    heading_change_ += std::abs(sim::wrapAngle(sample.robot.yaw - last_robot_.yaw));
  }
  // Acceleration and jerk as differences of the velocity vector over the
  // fixed step: their means over the run are sum |dv| / T and sum |da| / T.
  if (has_last_ && dt > 0.0) {
    const sim::Vec2 acceleration = (sample.robot_velocity - last_velocity_) / dt;
    velocity_change_ += (sample.robot_velocity - last_velocity_).norm();
    if (has_acceleration_) acceleration_change_ += (acceleration - last_acceleration_).norm();
    last_acceleration_ = acceleration;
    has_acceleration_ = true;
  }
  time_ += dt;
  speed_integral_ += speed * dt;
  max_speed_ = std::max(max_speed_, speed);
  if (speed < kStillSpeed && std::abs(sample.turn_rate) < kStillTurn) time_not_moving_ += dt;

  double closest = kInf;
  double clearance = kInf;
  for (size_t i = 0; i < sample.humans.size() && i < humans_.size(); ++i) {
    HumanMetrics& h = humans_[i];
    const PhysicsHuman& person = sample.humans[i];
    const double distance = (person.position - robot).norm();
    const double surface = distance - robot_radius_ - h.radius;
    if (distance < h.min_distance_m) {
      h.min_distance_m = distance;
      h.closest_time_s = time_;
    }
    h.min_clearance_m = std::min(h.min_clearance_m, surface);
    closest = std::min(closest, distance);
    clearance = std::min(clearance, surface);
    // A band is intruded when the clearance falls below its outer edge.
    HumanTrack& track = tracks_[i];
    int* intrusions[3] = {&h.intimate_intrusions, &h.personal_intrusions, &h.social_intrusions};
    for (int band = 0; band < 3; ++band) {
      const bool inside = surface < kBands[band];
      if (inside && !track.inside_band[band]) ++*intrusions[band];
      track.inside_band[band] = inside;
    }
    contactStep(i, sample, surface);
    const double force = person.robot_force.norm();
    h.social_force_m_s += force * dt;
    h.social_work += std::abs(person.robot_force.dot(person.velocity)) * dt;
  }
  if (std::isfinite(closest)) {
    closest_integral_ += closest * dt;
    closest_max_ = std::max(closest_max_, closest);
  }
  if (clearance < kBands[0]) time_under_intimate_ += dt;
  if (clearance < kBands[1]) time_under_personal_ += dt;
  if (clearance < kBands[2]) time_under_social_ += dt;

  last_robot_ = sample.robot;
  last_velocity_ = sample.robot_velocity;
  has_last_ = true;
}

void MetricsRecorder::controlStep(const StepRecord& record) {
  ++steps_;
  if (!has_start_) {
    start_ = record.robot;
    has_start_ = true;
  }
  last_record_robot_ = record.robot;
  if (!record.planner_ok) ++planner_failures_;
  if (record.mode == planner::PlannerMode::PassThrough) ++pass_through_steps_;
  for (size_t i = 0; i < record.humans.size() && i < humans_.size(); ++i) {
    HumanMetrics& h = humans_[i];
    const double ttc = timeToCollision(record, i);
    h.min_time_to_collision_s = std::min(h.min_time_to_collision_s, ttc);
    min_ttc_ = std::min(min_ttc_, ttc);
    if (record.humans[i].visible && !h.robot_saw.happened) h.robot_saw = sightingAt(record, i);
    if (record.humans[i].sees_robot && !h.person_saw.happened) h.person_saw = sightingAt(record, i);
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
  s.min_first_seen_time_to_collision_s = kInf;
  s.min_first_sees_robot_distance_m = kInf;
  s.min_first_sees_robot_time_to_collision_s = kInf;
  s.min_time_first_seen_to_closest_s = kInf;
  for (const auto& h : humans_) {
    s.min_human_distance_m = std::min(s.min_human_distance_m, h.min_distance_m);
    s.min_human_clearance_m = std::min(s.min_human_clearance_m, h.min_clearance_m);
    if (h.robot_saw.happened) {
      s.min_first_seen_distance_m = std::min(s.min_first_seen_distance_m, h.robot_saw.distance_m);
      s.min_first_seen_time_to_collision_s =
          std::min(s.min_first_seen_time_to_collision_s, h.robot_saw.time_to_collision_s);
      s.min_time_first_seen_to_closest_s =
          std::min(s.min_time_first_seen_to_closest_s, h.closest_time_s - h.robot_saw.time_s);
    }
    if (h.person_saw.happened) {
      s.min_first_sees_robot_distance_m = std::min(s.min_first_sees_robot_distance_m, h.person_saw.distance_m);
      s.min_first_sees_robot_time_to_collision_s =
          std::min(s.min_first_sees_robot_time_to_collision_s, h.person_saw.time_to_collision_s);
    }
    s.intimate_space_intrusions += h.intimate_intrusions;
    s.personal_space_intrusions += h.personal_intrusions;
    s.social_space_intrusions += h.social_intrusions;
    s.robot_on_person_collisions += h.robot_on_person_collisions;
    s.person_on_robot_collisions += h.person_on_robot_collisions;
    s.robot_on_person_contact_steps += h.robot_on_person_contact_steps;
    s.person_on_robot_contact_steps += h.person_on_robot_contact_steps;
    s.social_force_on_humans_m_s += h.social_force_m_s;
    s.social_work_on_humans += h.social_work;
  }
  s.contacts = contacts;
  const double fraction = time_ > 0.0 ? 1.0 / time_ : 0.0;
  s.mean_speed = speed_integral_ * fraction;
  s.max_speed = max_speed_;
  s.time_fraction_clearance_under_0_45m = time_under_intimate_ * fraction;
  s.time_fraction_clearance_under_1_2m = time_under_personal_ * fraction;
  s.time_fraction_intimate = time_under_intimate_ * fraction;
  s.time_fraction_personal = (time_under_personal_ - time_under_intimate_) * fraction;
  s.time_fraction_social = (time_under_social_ - time_under_personal_) * fraction;
  s.avg_closest_human_distance_m = humans_.empty() ? kInf : closest_integral_ * fraction;
  s.max_closest_human_distance_m = humans_.empty() ? kInf : closest_max_;
  s.min_time_to_collision_s = min_ttc_;
  s.steps = steps_;
  s.sim_time_s = end.time;
  s.planner_failures = planner_failures_;
  s.time_fraction_pass_through = steps_ > 0 ? static_cast<double>(pass_through_steps_) / steps_ : 0.0;
  s.planner_ms_median = percentile(planner_ms_, 0.5);
  s.planner_ms_p99 = percentile(planner_ms_, 0.99);

  // The path. Path irregularity (Guzzi et al. 2013, as SocNavBench states
  // it): the turning beyond the least a direct path needs (facing the goal
  // from the start), per metre travelled.
  s.shortest_path_length_m = shortest_path_;
  s.path_length_ratio = std::isfinite(shortest_path_) && shortest_path_ > 0.0 ? path_length_ / shortest_path_ : kInf;
  s.cumulative_heading_change_rad = heading_change_;
  const sim::Vec2 to_goal = goal_.position() - start_.position();
  const double least_turn =
      to_goal.norm() > 0.0 ? std::abs(sim::wrapAngle(std::atan2(to_goal.y(), to_goal.x()) - start_.yaw)) : 0.0;
  s.path_irregularity_rad_m = path_length_ > 0.0 ? std::max(heading_change_ - least_turn, 0.0) / path_length_ : kInf;
  s.mean_acceleration_m_s2 = velocity_change_ * fraction;
  s.mean_jerk_m_s3 = acceleration_change_ * fraction;
  s.time_not_moving_s = time_not_moving_;
  s.final_distance_to_goal_m = (last_record_robot_.position() - goal_.position()).norm();
  return s;
}

}  // namespace lookout::scenarios
