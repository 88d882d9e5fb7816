// Drawing one episode's variation (see variation.hpp).

#include "lookout/scenarios/variation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "lookout/agents/track_player.hpp"
#include "lookout/scenarios/scenario.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::scenarios {

namespace {

// Uniform over [-half, half].
double around(sim::Rng& rng, double half) { return half > 0.0 ? rng.uniform(-half, half) : 0.0; }

// Uniform over the disc of `radius` around `centre` (the square root makes
// the area, not the radius, uniform), retried until a body of `body` radius
// there is clear of walls and on the map.
sim::Vec2 clearPointInDisc(sim::Rng& rng, const sim::Vec2& centre, double radius, double body,
                           const sim::DistanceField& field, const Scenario& scenario, const std::string& who) {
  if (radius <= 0.0) return centre;
  for (int attempt = 0; attempt < kPlacementTries; ++attempt) {
    const double r = radius * std::sqrt(rng.uniform());
    const double angle = rng.uniform(-sim::kPi, sim::kPi);
    const sim::Vec2 point = centre + r * sim::Vec2(std::cos(angle), std::sin(angle));
    if (field.grid().contains(point) && field.clearance(point) >= body) return point;
  }
  throw sim::InputError(scenario.path, scenario.variation.line, "variation",
                        "no start for " + who + " clear of walls within the disc of " + std::to_string(radius) +
                            " m after " + std::to_string(kPlacementTries) + " draws; make the disc smaller");
}

void varyRobot(Scenario& scenario, const sim::DistanceField& field, sim::Rng& rng) {
  const RobotVariation& v = scenario.variation.robot;
  RobotSpec& robot = scenario.robot;
  const sim::Vec2 start =
      clearPointInDisc(rng, robot.start.position(), v.start_radius, robot.radius, field, scenario, "the robot");
  robot.start.x = start.x();
  robot.start.y = start.y();
  robot.start.yaw = sim::wrapAngle(robot.start.yaw + around(rng, v.start_yaw));
}

void varyHuman(Scenario& scenario, agents::HumanConfig& human, const sim::DistanceField& field, sim::Rng& rng) {
  const HumanVariation& v = scenario.variation.humans;
  // A recorded person's path is the record: it is not moved (its start is
  // on its track), only shifted in time below.
  const bool tracked = !human.track.empty();
  if (!tracked) {
    human.start = clearPointInDisc(rng, human.start, v.start_radius, human.radius, field, scenario,
                                   "human '" + human.name + "'");
  }
  // A person who stands still in the file stays still; the others stay
  // within the speed rule of the human's field list (at most 5 m/s).
  if (human.preferred_speed > 0.0) {
    const double max_speed = agents::humanFields().find("speed")->range.max;
    human.preferred_speed = std::clamp(human.preferred_speed + around(rng, v.speed), 0.1, max_speed);
  }
  // Both shifts are drawn whatever the kind, so that the draws after them do
  // not depend on it; the kind decides what each shift moves.
  const double distance = around(rng, v.trigger_distance);
  const double time = around(rng, v.trigger_time);
  human.trigger.vary(distance, time);
  // Played `time` later, as an at_time trigger is: the file's time at the
  // trigger moves back by it.
  if (tracked) {
    human.track.time_offset -= time;
    human.start = agents::trackStart(human.track);
  }
  agents::SocialForceParams& social = human.social;
  social.relaxation_time = std::max(0.05, social.relaxation_time + around(rng, v.relaxation_time));
  social.robot_strength = std::max(0.0, social.robot_strength + around(rng, v.robot_strength));
  human.field_of_view = std::clamp(human.field_of_view + around(rng, v.field_of_view), 0.1, 2.0 * sim::kPi);
}

void varySensors(Scenario& scenario) {
  const SensorVariation& v = scenario.variation.sensors;
  perception::PerceptionConfig& p = scenario.robot.perception;
  if (v.lidar_range_noise_stddev) p.lidar.range_noise_stddev = *v.lidar_range_noise_stddev;
  if (v.lidar_dropout_probability) p.lidar.dropout_probability = *v.lidar_dropout_probability;
  if (v.tracker_position_noise_stddev) p.tracker.position_noise_stddev = *v.tracker_position_noise_stddev;
}

}  // namespace

void applyVariation(Scenario& scenario, const sim::DistanceField& field, sim::Rng& rng) {
  if (!scenario.variation.enabled) return;
  sim::Rng robot_rng(rng.next());
  varyRobot(scenario, field, robot_rng);
  for (auto& human : scenario.humans) {
    sim::Rng human_rng(rng.next());
    varyHuman(scenario, human, field, human_rng);
  }
  varySensors(scenario);
}

}  // namespace lookout::scenarios
