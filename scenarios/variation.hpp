#pragma once
// How the runs of a scenario vary with the seed: the scenario file's
// `variation:` block. Each episode draws its own variation from its one
// seeded generator before the first step, so that `--seed` changes where the
// people start, how fast they walk, when they set off, where the robot
// starts, and how noisy its sensors are; the same seed gives the same draw.
// `variation: none` (or `lookout run --canonical`) runs the scenario exactly
// as written: nothing is drawn, nothing is changed.
//
// Every range is a half-width around the written value: `speed: 0.2` on a
// human written at 1.3 m/s draws uniformly from [1.1, 1.5] m/s. Positions are
// drawn uniformly over a disc around the written one, again until the disc
// of the body is clear of walls (at most kPlacementTries draws).
//
// A recorded person (a human with a `track:`) is not moved: its track is the
// record. Its speed (walked after a switch to the social force), trigger,
// reaction and social force vary as any human's, and the trigger_time shift
// also plays its track that much later (track.time_offset minus the shift).

#include <optional>

#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::scenarios {

struct Scenario;

struct RobotVariation {
  double start_radius = 0.0;   // m, disc around robot.start
  double start_yaw = 0.0;      // rad, half-width around robot.start's yaw
};

struct HumanVariation {
  double start_radius = 0.0;      // m, disc around each human's start
  double speed = 0.0;             // m/s, half-width around each human's speed
  double trigger_distance = 0.0;  // m: robot_within's distance, and robot_crosses's line
                                  // shifted along its normal
  double trigger_time = 0.0;      // s, at_time's time
  double relaxation_time = 0.0;   // s, half-width of the social force's tau
  double robot_strength = 0.0;    // m/s^2, half-width of the robot's repulsion A
  double field_of_view = 0.0;     // rad, half-width of the full field-of-view angle
};

// Sensor noise in a varied run: each value, when given, replaces the
// perception block's own for the varied runs (a canonical run keeps the
// perception block's).
struct SensorVariation {
  std::optional<double> lidar_range_noise_stddev;      // m
  std::optional<double> lidar_dropout_probability;     // 0..1
  std::optional<double> tracker_position_noise_stddev; // m
};

struct Variation {
  bool enabled = false;  // false: `variation: none`, or no block at all
  RobotVariation robot;
  HumanVariation humans;
  SensorVariation sensors;
  int line = 0;          // the block's line, for errors found when drawing
};

constexpr int kPlacementTries = 100;

// Draws this episode's variation of `scenario` from `rng` and applies it in
// place. `rng` gives one number per body, in a fixed order (the robot, then
// each human in the file's order), which seeds that body's own generator:
// a body's draw then does not depend on how many tries the bodies before it
// needed to find a clear position. Sensor noise is set here and drawn by
// perception at every step, from `rng` again.
// Throws sim::InputError naming the variation block's line when no clear
// position is found within kPlacementTries draws.
void applyVariation(Scenario& scenario, const sim::DistanceField& field, sim::Rng& rng);

}  // namespace lookout::scenarios
