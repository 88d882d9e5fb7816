#pragma once
// The Box2D world: static geometry (merged grid cells plus exact scenario
// walls), one robot disc and the humans' discs, stepped at a fixed time step.
// Bodies are driven by velocity: each step their commanded velocity is set and
// the solver resolves contacts, so a body that is blocked stops.
//
// Contacts and determinism: Box2D is deterministic for the same binary and the
// same sequence of calls, so the world is only ever touched in a fixed order
// (bodies created in scenario order, one step() per physics tick).

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "lookout/sim/geometry.hpp"
#include "lookout/sim/occupancy_grid.hpp"

class b2World;
class b2Body;

namespace lookout::sim {

enum class BodyKind : std::uint8_t { Robot, Human, Wall };

// Contact begin events counted by the kinds of the two bodies.
struct ContactCounts {
  int robot_human = 0;
  int robot_wall = 0;
  int human_wall = 0;
  int human_human = 0;
};

using BodyId = int;

struct WorldConfig {
  double time_step = 0.01;  // s, the physics step (100 Hz)
  int velocity_iterations = 8;
  int position_iterations = 3;
  double robot_mass = 100.0;  // kg, a PR2-sized base
  double human_mass = 70.0;   // kg
};

// True when the wall keeps a shape in the world: at least two of its
// vertices 1 cm apart (closer vertices are merged). The scenario reader
// refuses smaller walls with their line; the world checks it as a precondition.
bool wallHasShape(const Polygon& wall);

class World {
 public:
  // grid: blocked cells merged into few static boxes (may be an empty grid);
  // walls: exact static polygons from the scenario (convex ones of up to 8
  // vertices as solid polygons, others as a one-sided loop facing out, two
  // points closer than 1 cm merged). Throws InputError for a wall smaller
  // than 1 cm.
  World(const WorldConfig& config, const OccupancyGrid& grid, const std::vector<Polygon>& walls);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // Dynamic discs; ids count up from 0 in the order of creation. The robot may
  // rotate, humans keep a fixed rotation.
  BodyId addRobot(const Pose2& start, double radius);
  BodyId addHuman(const Vec2& position, double radius);

  // Velocity in the world frame, applied at every step from now on (until set
  // again). Non-finite values are treated as zero.
  void setVelocity(BodyId body, const Vec2& linear, double angular);

  Pose2 pose(BodyId body) const;
  Vec2 linearVelocity(BodyId body) const;
  double angularVelocity(BodyId body) const;
  BodyKind kind(BodyId body) const;

  // Advances one time step.
  void step();

  double time() const { return steps_ * config_.time_step; }
  long long steps() const { return steps_; }
  double timeStep() const { return config_.time_step; }
  // Contact events: one each time two bodies start to touch (several fixtures
  // of the static geometry touched at once count as one wall contact).
  const ContactCounts& contacts() const;
  // True while bodies a and b touch (robot-human contact now, say).
  bool touching(BodyId a, BodyId b) const;
  // True while `body` touches any static geometry.
  bool touchingWall(BodyId body) const;
  int bodyCount() const { return static_cast<int>(bodies_.size()); }

  // Number of static fixtures built (merged grid boxes plus wall shapes).
  int staticShapeCount() const { return static_shapes_; }

  // Nearest static-geometry hit along from -> to (Box2D's own ray cast), as a
  // fraction of the way; nullopt when nothing is hit. For cross-checking casts.
  std::optional<double> rayCastStatic(const Vec2& from, const Vec2& to) const;

 private:
  struct ContactListener;
  WorldConfig config_;
  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactListener> listener_;
  std::vector<b2Body*> bodies_;
  std::vector<BodyKind> kinds_;
  std::vector<Vec2> commanded_linear_;
  std::vector<double> commanded_angular_;
  long long steps_ = 0;
  int static_shapes_ = 0;
};

}  // namespace lookout::sim
