#pragma once
// A robot sensor: each control step it takes one reading of the world as the
// simulator has it and writes it into the step's PerceptionResult, where the
// tracker and the detectors read it. A sensor is one class and one line of
// sensor_registry.cpp; its name is the key of its config block under
// `robot.sensors`.

#include <vector>

#include "lookout/perception/grid_ray_caster.hpp"
#include "lookout/perception/perception_result.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::perception {

// A human as the simulator hands it to the sensors: exact, not perceived.
struct HumanCircle {
  Vec2 position = Vec2::Zero();
  double radius = 0.3;
  int id = -1;  // the simulator's human index
};

// The world at one control step, as every sensor is given it.
struct SensorInput {
  double time;                             // s
  Pose2 robot;                             // the base's pose in the world
  const std::vector<HumanCircle>& humans;  // the humans, ground truth
  const GridRayCaster& map;                // the static map
};

class Sensor {
 public:
  virtual ~Sensor() = default;

  // Its `robot.sensors` key; the registry checks it against its line's name.
  virtual const char* name() const = 0;

  // Writes this step's reading into `result`. Draws from rng only for its
  // own noise, in a fixed order, so that a run replays from its seed.
  virtual void sense(const SensorInput& input, sim::Rng& rng, PerceptionResult& result) const = 0;
};

}  // namespace lookout::perception
