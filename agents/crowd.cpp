// The crowd's step. beforePhysics reads only the states of the last
// afterPhysics (one snapshot), so the forces do not depend on the order in
// which humans are visited; the world is then touched in config order, which
// keeps Box2D's replay deterministic.
//
// The pair force is summed over every other human, or, for a human with a
// cut-off (human_cutoff > 0), over those within it, summed in index order as
// well: the pairs come from lists built through a uniform grid a skin wider
// than the cut-off and kept for many steps, each pair worked out once for
// both ends (addPairPushes). The cut-off radius: the push is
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
    if (listsStale(cutoff)) {
      const double listed = cutoff + kListSkin;
      neighbours_.build(positions_, listed / 4.0);
      pairs_.build(positions_, listed, neighbours_);
      listed_positions_ = positions_;
      listed_cutoff_ = cutoff;
    }
    sides_.clear();
    pushes_.clear();
    for (int i = 0; i < size(); ++i) {
      const SocialForceParams& p = configs_[i].social;
      const HumanState& state = states_[i];
      const bool pushes = state.started && !state.replaying && p.human_cutoff > 0.0;
      sides_.push_back({p.human_cutoff * p.human_cutoff, p.human_range, p.step_time, pushes});
      pushes_.emplace_back(discs_[static_cast<std::size_t>(i)], headingOf(state), p.human_strength, p.human_range, p);
    }
    addPairPushes();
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
    if (p.human_cutoff > 0.0) {
      f.humans = pair_sums_[static_cast<std::size_t>(i)];
    } else {
      const DiscPush push(self, heading, p.human_strength, p.human_range, p);
      for (int j = 0; j < size(); ++j) {
        if (j != i) f.humans += push.from(discs_[static_cast<std::size_t>(j)]);
      }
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

// The lists hold every pair within cutoff + skin when they were built, so
// they still hold every pair within the cut-off while no one has moved more
// than half the skin since (the triangle inequality: |p_i - p_j| <= cutoff now
// gives at most cutoff + skin then). The rebuild comes a little before half
// the skin, so that rounding in the squared distances cannot matter.
bool Crowd::listsStale(double cutoff) const {
  if (listed_positions_.size() != positions_.size() || listed_cutoff_ != cutoff) return true;
  const double moved = 0.45 * kListSkin;
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    if (!((positions_[i] - listed_positions_[i]).squaredNorm() <= moved * moved)) return true;
  }
  return false;
}

// The pair pushes of everyone who has a cut-off, summed in pair_sums_: each
// pair within the lists once, in their order (the lower index i increasing,
// then the higher j). A human's sum so gets its terms in increasing index of
// the other, as the loop over everyone adds them: those from lower indices
// while the pass is at them, then those from higher ones at its own turn.
// Each end takes the push only within its own cut-off (the same test as
// NeighbourGrid::within). Where both ends push, stand apart and share B and
// step_time, the lower one's look (direction and exp, DiscPush::Look) serves
// the other end mirrored: the same bits as its own.
void Crowd::addPairPushes() {
  pair_sums_.assign(states_.size(), Vec2::Zero());
  for (int i = 0; i < size(); ++i) {
    const std::size_t a = static_cast<std::size_t>(i);
    const PairSide& low = sides_[a];
    const Vec2& position = discs_[a].position;
    // In three passes over i's list, so that the square roots, divisions
    // and exps of one pair need not wait for the last pair's: who feels
    // whom and the lower end's looks up to their exps; the exps; the pushes.
    feels_.clear();
    batch_.clear();
    for (int s = pairs_.begin(i); s < pairs_.end(i); ++s) {
      const std::size_t b = static_cast<std::size_t>(pairs_.neighbour(s));
      const PairSide& high = sides_[b];
      // The same bits from either end: the offset only changes sign.
      const double d2 = (discs_[b].position - position).squaredNorm();
      const bool low_feels = low.pushes && d2 <= low.cutoff_squared;
      const bool high_feels = high.pushes && d2 <= high.cutoff_squared;
      const bool shared = d2 > 0.0 && high.range == low.range && high.step_time == low.step_time;
      feels_.push_back(static_cast<std::uint8_t>((low_feels ? kLowFeels : 0) | (high_feels ? kHighFeels : 0) |
                                                 (shared ? kShared : 0)));
      if (low_feels) batch_.push_back(pushes_[a].exponentOf(discs_[b]));
    }
    for (DiscPush::Look& look : batch_) look.closeness = disc_push::boundedExp(look.closeness);
    std::size_t k = 0;
    for (int s = pairs_.begin(i); s < pairs_.end(i); ++s) {
      const std::uint8_t feels = feels_[static_cast<std::size_t>(s - pairs_.begin(i))];
      if (feels == 0 || feels == kShared) continue;
      const std::size_t b = static_cast<std::size_t>(pairs_.neighbour(s));
      if (!(feels & kLowFeels)) {
        pair_sums_[b] += pushes_[b].from(discs_[a]);
        continue;
      }
      const DiscPush::Look& look = batch_[k++];
      pair_sums_[a] += pushes_[a].from(look);
      if (!(feels & kHighFeels)) continue;
      pair_sums_[b] += (feels & kShared) ? pushes_[b].from(look.mirrored()) : pushes_[b].from(discs_[a]);
    }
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
