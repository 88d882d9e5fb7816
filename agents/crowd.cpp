// The crowd's step. beforePhysics reads only the states of the last
// afterPhysics (one snapshot), so the forces do not depend on the order in
// which humans are visited; the world is then touched in config order, which
// keeps Box2D's replay deterministic.
//
// The pair force is summed over every other human, or, for a human with a
// cut-off (human_cutoff > 0), over those within it, found through a uniform
// grid and neighbour lists and summed in index order as well. The cut-off radius: the push is
// A exp((r_i + r_j - b) / B), and b, the ellipse's semi-minor axis, is
// smallest when the two close head-on: b = sqrt(|d| (|d| - |y|)) with
// |y| = closing speed * step_time, at most 2 * 1.3 * 1.3 m/s * 1 s = 3.4 m
// (max_speed_factor times the paper's walking speed). At |d| = 5 m that is
// b = sqrt(5 * 1.6) = 2.83 m, so with A = 2.1, B = 0.3, r_i + r_j = 0.6 a
// dropped push is at most 2.1 exp(-2.23 / 0.3) = 1.2e-3 m/s^2 (at walking
// pace, y = 0, b = |d|: 2.1 exp(-4.4 / 0.3) = 9e-7).

#include "lookout/agents/crowd.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "lookout/agents/human_checks.hpp"
#include "lookout/agents/line_of_sight.hpp"
#include "lookout/agents/route_follower.hpp"
#include "lookout/agents/track_player.hpp"

namespace lookout::agents {

namespace {

// Below this speed (m/s) the heading stays put: a human holding its place
// sways by millimetres and should not spin round.
constexpr double kTurnSpeed = 0.05;

Vec2 headingOf(const HumanState& state) { return {std::cos(state.yaw), std::sin(state.yaw)}; }

bool seesRobot(const HumanConfig& human, const HumanState& state, const sim::OccupancyGrid& grid,
               const Vec2& robot) {
  return inFieldOfView(state.position, state.yaw, human.field_of_view, human.sight_range, robot) &&
         lineOfSight(grid, state.position, robot);
}

// Where the human will go first: its first waypoint, or its track's points.
std::vector<Vec2> firstMoves(const HumanConfig& human) {
  std::vector<Vec2> out;
  if (!human.route.empty()) out.push_back(human.route.front().position);
  for (const TrackPoint& p : human.track.points) out.push_back(p.position);
  return out;
}

Vec2 capSpeed(const Vec2& velocity, double max_speed) {
  const double speed = velocity.norm();
  if (speed <= max_speed) return velocity;
  return max_speed > 0.0 ? Vec2(velocity * (max_speed / speed)) : Vec2::Zero();
}

}  // namespace

Crowd::Crowd(std::vector<HumanConfig> configs, sim::World& world, const sim::DistanceField& field)
    : configs_(std::move(configs)), world_(world), field_(field) {
  // A recorded person starts where its track starts playing.
  for (HumanConfig& human : configs_) {
    if (!human.track.empty()) human.start = trackStart(human.track);
  }
  for (int i = 0; i < size(); ++i) checkHuman(configs_[i], i, field_);
  states_.resize(configs_.size());
  forces_.resize(configs_.size());
  for (int i = 0; i < size(); ++i) {
    const HumanConfig& human = configs_[i];
    HumanState& state = states_[i];
    state.position = human.start;
    state.leg_start = human.start;
    // Facing the first waypoint (or the track's first move) until it moves.
    for (const Vec2& next : firstMoves(human)) {
      if (next == human.start) continue;
      const Vec2 d = next - human.start;
      state.yaw = std::atan2(d.y(), d.x());
      break;
    }
    bodies_.push_back(world_.addHuman(human.start, human.radius));
  }
}

void Crowd::beforePhysics(double time, double dt, const RobotView& robot) {
  const Vec2 robot_position = robot.pose.position();
  const std::optional<Vec2> robot_before =
      has_last_robot_ ? std::optional<Vec2>(last_robot_position_) : std::nullopt;

  // Triggers, sight and route or track progress, each human on its own.
  for (int i = 0; i < size(); ++i) {
    HumanConfig& human = configs_[i];
    HumanState& state = states_[i];
    if (!state.started && human.trigger.fires({time, state.position, robot_position, robot_before})) {
      if (human.track.empty()) {
        startRoute(human, time, state);
      } else {
        startTrack(time, state);
      }
    }
    if (switchesToSocialForce(human, state, robot_position)) switchToSocialForce(human, time, state);
    state.sees_robot = seesRobot(human, state, field_.grid(), robot_position);
    if (state.replaying) {
      advanceTrack(human, time, state);
    } else {
      advanceRoute(human, dt, state);
    }
  }

  // The snapshot's discs in one compact array for the pair loop: reading a
  // radius from each neighbour's config (a large struct) costs a cache line.
  discs_.clear();
  for (int i = 0; i < size(); ++i) discs_.push_back({states_[i].position, configs_[i].radius, states_[i].velocity});

  // The neighbour grid, when someone has a cut-off. Cells of a quarter of
  // the largest: a query then reads 1.3 times the points in its disc (2.5
  // times with cells of the cut-off; uniform points, worked out in a
  // script). Measured on CrowdStep n:500, one run each: 10 % faster than
  // cells of the cut-off, 4 % faster than half of it, a sixth no better.
  double cutoff = 0.0;
  for (const HumanConfig& human : configs_) cutoff = std::max(cutoff, human.social.human_cutoff);
  if (cutoff > 0.0) {
    positions_.clear();
    for (const HumanState& state : states_) positions_.push_back(state.position);
    neighbours_.build(positions_, cutoff / 4.0);
    pairs_.build(positions_, cutoff, neighbours_);
    looks_.resize(static_cast<std::size_t>(pairs_.slots()));
    sides_.clear();
    for (int i = 0; i < size(); ++i) {
      const SocialForceParams& p = configs_[i].social;
      const bool pushes = states_[i].started && !states_[i].replaying && p.human_cutoff > 0.0;
      sides_.push_back({p.human_cutoff * p.human_cutoff, p.human_range, p.step_time, pushes});
    }
  }

  // Social force, then the velocity for this step.
  const Disc robot_disc{robot_position, robot.radius, robot.velocity};
  for (int i = 0; i < size(); ++i) {
    const HumanConfig& human = configs_[i];
    const HumanState& state = states_[i];
    const SocialForceParams& p = human.social;
    ForceTerms& f = forces_[i];
    f = ForceTerms{};
    if (!state.started) {
      world_.setVelocity(bodies_[i], Vec2::Zero(), 0.0);
      continue;
    }
    // A recorded person replays its track, pushed by nothing.
    if (state.replaying) {
      world_.setVelocity(bodies_[i], playbackVelocity(human, state, time, dt), 0.0);
      continue;
    }
    const Disc self{state.position, human.radius, state.velocity};
    const Vec2 heading = headingOf(state);
    f.driving = drivingForce(desiredVelocity(human, state), state.velocity, p.relaxation_time);
    const DiscPush push(self, heading, p.human_strength, p.human_range, p);
    auto pushedBy = [&](int j) {
      if (j != i) f.humans += push.from(discs_[static_cast<std::size_t>(j)]);
    };
    if (p.human_cutoff > 0.0) {
      addNeighbourPushes(i, push, f.humans);
    } else {
      for (int j = 0; j < size(); ++j) pushedBy(j);
    }
    if (state.sees_robot) {
      f.robot = discRepulsion(self, heading, robot_disc, p.robot_strength, p.robot_range, p);
    }
    f.walls = wallRepulsion(field_, state.position, human.radius, p.wall_strength, p.wall_range, p.wall_cutoff,
                            &walls_);
    Vec2 velocity = state.velocity + f.total() * dt;
    if (!velocity.allFinite()) velocity = Vec2::Zero();  // never hand Box2D a NaN
    velocity = capSpeed(velocity, p.max_speed_factor * human.preferred_speed);
    world_.setVelocity(bodies_[i], velocity, 0.0);
  }

  last_robot_position_ = robot_position;
  has_last_robot_ = true;
}

// The pushes of i's neighbours within its cut-off, in increasing index
// order: the neighbours that NeighbourGrid::within(position, cut-off) gives,
// by the same test. A pair's look (direction and exp, DiscPush::Look) is
// worked out by the first of the two to come and left, mirrored, in the
// other's slot, when both push through the lists, see each other within
// their cut-offs, stand apart and share B and step_time.
void Crowd::addNeighbourPushes(int i, const DiscPush& push, Vec2& sum) {
  const PairSide& self = sides_[static_cast<std::size_t>(i)];
  const Vec2& position = discs_[static_cast<std::size_t>(i)].position;
  for (int s = pairs_.begin(i); s < pairs_.end(i); ++s) {
    const int j = pairs_.neighbour(s);
    const std::size_t k = static_cast<std::size_t>(j);
    const Disc& disc = discs_[k];
    const double d2 = (disc.position - position).squaredNorm();
    if (!(d2 <= self.cutoff_squared)) continue;
    const PairSide& other = sides_[k];
    const bool shared = other.pushes && d2 <= other.cutoff_squared && d2 > 0.0 && other.range == self.range &&
                        other.step_time == self.step_time;
    if (shared && j < i) {
      sum += push.from(looks_[static_cast<std::size_t>(s)]);  // left by j
      continue;
    }
    const DiscPush::Look look = push.look(disc);
    if (shared) looks_[static_cast<std::size_t>(pairs_.mirror(s))] = look.mirrored();
    sum += push.from(look);
  }
}

void Crowd::afterPhysics() {
  for (int i = 0; i < size(); ++i) {
    HumanState& state = states_[i];
    state.position = world_.pose(bodies_[i]).position();
    state.velocity = world_.linearVelocity(bodies_[i]);
    if (state.velocity.norm() > kTurnSpeed) {
      state.yaw = std::atan2(state.velocity.y(), state.velocity.x());
    }
  }
}

}  // namespace lookout::agents
