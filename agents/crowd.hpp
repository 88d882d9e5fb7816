#pragma once
// All humans of an episode: their bodies in the world, their triggers, route
// following or track replay, and social-force avoidance. Stepped once per
// physics step.

#include <cstdint>
#include <vector>

#include "lookout/agents/human.hpp"
#include "lookout/agents/neighbour_grid.hpp"
#include "lookout/agents/neighbour_pairs.hpp"
#include "lookout/agents/social_force.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/robot_description.hpp"
#include "lookout/sim/world.hpp"

namespace lookout::agents {

// What the humans know about the robot this step.
struct RobotView {
  sim::Pose2 pose;
  Vec2 velocity = Vec2::Zero();
  double radius = sim::RobotDescription{}.radius;  // m, the robot's footprint
};

class Crowd {
 public:
  // Creates one body per human in `world`, in config order. `field` (and its
  // grid) must outlive the crowd. Throws sim::InputError for a config the
  // model cannot use or a start or waypoint overlapping a wall (checkHuman).
  Crowd(std::vector<HumanConfig> configs, sim::World& world, const sim::DistanceField& field);

  // Before world.step(): fires triggers, advances routes and tracks (and
  // switches a recorded person to the social force when the robot is close),
  // computes the social force and sets each body's velocity for this step.
  void beforePhysics(double time, double dt, const RobotView& robot);
  // After world.step(): reads the bodies' new positions and velocities.
  void afterPhysics();

  const std::vector<HumanState>& states() const { return states_; }
  // The configs as walked: a recorded person's start is its track's first
  // point, and once switched to the social force its route is the rest of
  // its track.
  const std::vector<HumanConfig>& configs() const { return configs_; }
  sim::BodyId body(int human) const { return bodies_[human]; }
  int size() const { return static_cast<int>(configs_.size()); }
  // The social force terms of the last beforePhysics (zero for a human that
  // has not started).
  const std::vector<ForceTerms>& forces() const { return forces_; }

 private:
  std::vector<HumanConfig> configs_;
  std::vector<HumanState> states_;
  std::vector<sim::BodyId> bodies_;
  std::vector<ForceTerms> forces_;
  std::vector<Disc> discs_;        // the snapshot's discs, in config order
  std::vector<Vec2> positions_;    // the snapshot's positions, for the grid
  NeighbourGrid neighbours_;       // of positions_, when a human has a cut-off
  // What the pair loop needs of each human, compact (the configs are large).
  struct PairSide {
    double cutoff_squared = 0.0;  // human_cutoff^2
    double range = 0.0;           // human_range
    double step_time = 0.0;
    bool pushes = false;          // walks its neighbour list this step
  };
  void addPairPushes();
  // Whether pairs_ may miss a pair within `cutoff` (someone moved too far
  // since the lists were built, or the cut-off changed).
  bool listsStale(double cutoff) const;
  // The lists are built kListSkin (m) wider than the largest cut-off and kept
  // while no one has moved nearly half of it: at walking pace (at most
  // 1.7 m/s) one build lasts a dozen steps of 10 ms or more.
  static constexpr double kListSkin = 0.4;
  NeighbourPairs pairs_;           // within the largest cut-off plus the skin, at listed_positions_
  std::vector<Vec2> listed_positions_;  // the positions pairs_ was built at
  double listed_cutoff_ = 0.0;
  std::vector<PairSide> sides_;
  std::vector<DiscPush> pushes_;   // each human's, for the pair pass
  std::vector<Vec2> pair_sums_;    // each human's pushes of its neighbours this step
  // addPairPushes' scratch for one human's list: per slot who feels whom,
  // and the lower end's looks.
  static constexpr std::uint8_t kLowFeels = 1;
  static constexpr std::uint8_t kHighFeels = 2;
  static constexpr std::uint8_t kShared = 4;  // apart, same B and step_time
  std::vector<std::uint8_t> feels_;
  std::vector<DiscPush::Look> batch_;
  sim::World& world_;
  const sim::DistanceField& field_;
  sim::NearestSquareCache walls_{&field_};  // the wall force's look-ups
  Vec2 last_robot_position_ = Vec2::Zero();
  bool has_last_robot_ = false;
};

}  // namespace lookout::agents
