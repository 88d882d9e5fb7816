#include "lookout/scenarios/episode.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>

#include "lookout/agents/crowd.hpp"
#include "lookout/perception/perception.hpp"
#include "lookout/planner/global/global_planner.hpp"
#include "lookout/planner/profiles.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/scenarios/scenario_writer.hpp"
#include "lookout/sim/clock.hpp"
#include "lookout/sim/diff_drive.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/programmer_error.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/fnv1a.hpp"
#include "lookout/sim/rng.hpp"
#include "lookout/scenarios/variation.hpp"
#include "lookout/sim/world.hpp"

namespace lookout::scenarios {

namespace {

std::vector<std::string> humanNames(const Scenario& scenario) {
  std::vector<std::string> names;
  for (const auto& h : scenario.humans) names.push_back(h.name);
  return names;
}

std::vector<double> humanRadii(const Scenario& scenario) {
  std::vector<double> radii;
  for (const auto& h : scenario.humans) radii.push_back(h.radius);
  return radii;
}

// The index of the global path's point nearest the robot (0 for an empty path).
size_t nearestPoint(const std::vector<sim::Vec2>& path, const sim::Vec2& robot) {
  size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < path.size(); ++i) {
    const double d = (path[i] - robot).squaredNorm();
    if (d < best) {
      best = d;
      nearest = i;
    }
  }
  return nearest;
}

// The part of the global path still ahead: from the point nearest the robot on.
std::vector<sim::Vec2> pathAhead(const std::vector<sim::Vec2>& path, const sim::Vec2& robot) {
  if (path.empty()) return {};
  return std::vector<sim::Vec2>(path.begin() + static_cast<long>(nearestPoint(path, robot)), path.end());
}

// The length of a polyline; infinity for none (no path found).
double pathLength(const std::vector<sim::Vec2>& path) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace

Scenario resolveScenario(const Scenario& scenario, const EpisodeOptions& options) {
  Scenario resolved = scenario;
  if (options.planner) resolved.planner.params.profile = *options.planner;
  if (options.seed) resolved.simulation.seed = *options.seed;
  if (options.canonical) resolved.variation.enabled = false;
  return resolved;
}

std::string resolvedScenarioHash(const Scenario& resolved, const sim::OccupancyGrid& grid) {
  // FNV-1a, 64 bits: the scenario as a file, without the map file's path
  // (which differs from one machine to the next), then the grid itself.
  sim::Fnv1a hash;
  auto add = [&hash](const void* data, size_t size) { hash.add(data, size); };
  Scenario portable = resolved;
  portable.map.file.clear();
  // A track by its file's name and its rows, not by its path.
  for (auto& human : portable.humans) {
    human.track.file = std::filesystem::path(human.track.file).filename().string();
  }
  const std::string text = writeScenarioYaml(portable);
  add(text.data(), text.size());
  for (const auto& human : portable.humans) {
    for (const agents::TrackPoint& p : human.track.points) {
      const double row[3] = {p.time, p.position.x(), p.position.y()};
      add(row, sizeof(row));
    }
  }
  const double geometry[3] = {grid.resolution(), grid.origin().x(), grid.origin().y()};
  add(geometry, sizeof(geometry));
  const int size[2] = {grid.width(), grid.height()};
  add(size, sizeof(size));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const std::int8_t cell = static_cast<std::int8_t>(grid.at(x, y));
      add(&cell, 1);
    }
  }
  return hash.hex();
}

struct Episode::State {
  Scenario scenario;
  StaticMap map;
  sim::DistanceField field;
  sim::Rng rng;
  sim::FixedClock clock;
  sim::World world;
  sim::BodyId robot = -1;
  sim::DiffDrive drive;
  agents::Crowd crowd;
  perception::Perception perception;
  planner::GlobalPlanner global_planner;
  std::unique_ptr<planner::LocalPlanner> local_planner;
  EpisodeInfo info;
  MetricsRecorder metrics;
  std::vector<EpisodeObserver*> observers;
  EpisodeOptions options;

  std::vector<sim::Vec2> global_path;
  std::string scenario_hash;
  double last_replan = -1e9;  // the last time a replan was due
  double last_plan = -1e9;    // the last time the global planner ran
  int record_index = 0;
  double last_progress = -1e9;  // the last time progress was reported

  // The control step sensed and not yet acted on.
  StepRecord record;
  planner::LocalPlannerInput input;
  std::vector<sim::Vec2> ahead;      // the global path ahead, input.global_path's
  std::optional<EpisodeEnd> ending;  // set when the sensed step ends the episode
  bool started = false;
  bool ended = false;                // the ending step was acted on
  std::chrono::steady_clock::time_point wall_start;

  State(const Scenario& s, const EpisodeOptions& o, StaticMap static_map, sim::DistanceField static_field,
        const sim::Rng& seeded)
      : scenario(s),
        map(std::move(static_map)),
        field(std::move(static_field)),
        rng(seeded),
        clock(s.simulation.time_step, s.simulation.control_rate),
        world(sim::WorldConfig{s.simulation.time_step}, map.map_file_grid, map.wall_polygons),
        drive(s.robot.limits),
        crowd(s.humans, world, field),
        perception(s.robot.perception, field),
        global_planner(field, s.planner.params.global, s.robot.description()),
        metrics(humanNames(s), s.robot.radius, humanRadii(s), s.robot.goal),
        options(o) {}

  sim::Pose2 robotPose() const { return world.pose(robot); }

  sim::Twist robotTwist() const {
    const sim::Pose2 pose = robotPose();
    const sim::Vec2 velocity = world.linearVelocity(robot);
    return {velocity.dot(sim::Vec2(std::cos(pose.yaw), std::sin(pose.yaw))), world.angularVelocity(robot)};
  }

  std::vector<perception::HumanCircle> humanCircles() const {
    std::vector<perception::HumanCircle> circles;
    for (int i = 0; i < crowd.size(); ++i) {
      circles.push_back({crowd.states()[i].position, crowd.configs()[i].radius, i});
    }
    return circles;
  }

  // At every replan_period; with replan_stray_distance > 0 only when the
  // robot left the path or the safety period ran out. The path is planned on
  // the static map, which no obstacle enters during an episode, and the
  // goal is fixed, so straying is the one reason left.
  void replanIfDue(double time, const sim::Pose2& pose) {
    if (time - last_replan < scenario.planner.replan_period && !global_path.empty()) return;
    last_replan = time;
    const planner::GlobalPlannerConfig& rule = scenario.planner.params.global;
    if (rule.replan_stray_distance > 0.0 && !global_path.empty() && time - last_plan < rule.replan_safety_period) {
      const sim::Vec2 nearest = global_path[nearestPoint(global_path, pose.position())];
      if ((nearest - pose.position()).norm() <= rule.replan_stray_distance) return;
    }
    const planner::GlobalPath path = global_planner.plan(pose.position(), scenario.robot.goal.position());
    last_plan = time;
    if (path.found) global_path = path.points;
  }

  // Senses the control step at `time`: the record's sensed half (robot,
  // perception, humans, contacts), the local planner's input and whether
  // this step ends the episode. The command half is act()'s.
  void sense(double time) {
    if (options.cancel != nullptr && options.cancel->load(std::memory_order_relaxed)) throw Cancelled();
    record = StepRecord();
    record.index = record_index++;
    record.time = time;
    record.robot = robotPose();
    record.robot_radius = scenario.robot.radius;
    record.twist = robotTwist();
    record.perception = perception.update(time, record.robot, humanCircles(), rng);

    replanIfDue(time, record.robot);
    input = planner::LocalPlannerInput();
    input.time = time;
    input.robot = {record.robot, record.twist};
    input.goal = scenario.robot.goal;
    ahead = pathAhead(global_path, record.robot.position());
    input.global_path = &ahead;
    input.field = &field;
    // Every track, seen now or within the tracker's forget time: a person
    // who left the field of view is planned around where the prediction
    // puts it now, its disc grown by the track's uncertainty.
    for (const auto& tracked : record.perception.humans) {
      planner::PlannedHuman human;
      human.id = tracked.id;
      human.position = tracked.prediction.empty() ? tracked.position : tracked.prediction.front().position();
      human.velocity = tracked.velocity;
      human.radius = tracked.radius + tracked.uncertainty;
      double t = 0.0;
      for (const auto& pose : tracked.prediction) {
        human.prediction.push_back({pose, t});
        t += tracked.prediction_dt;
      }
      input.humans.push_back(std::move(human));
    }
    input.invisible_humans = record.perception.invisible_humans;
    input.passage = record.perception.passage;
    input.perception = &record.perception;

    record.global_path = ahead;
    record.contacts = world.contacts();
    for (int i = 0; i < crowd.size(); ++i) {
      const agents::HumanState& h = crowd.states()[i];
      HumanRecord human;
      human.position = h.position;
      human.velocity = h.velocity;
      human.yaw = h.yaw;
      human.radius = crowd.configs()[i].radius;
      human.active = h.active;
      human.sees_robot = h.sees_robot;
      for (const auto& tracked : record.perception.humans) {
        if (tracked.id == i && tracked.visible) human.visible = true;
      }
      record.humans.push_back(human);
    }
    ending = endOf(record);
  }

  // Whether the sensed step ends the episode: at the goal, by the collision
  // rule, with no global path, or at the time limit, in that order.
  std::optional<EpisodeEnd> endOf(const StepRecord& sensed) const {
    EpisodeEnd end;
    end.time = sensed.time;
    const double to_goal = (sensed.robot.position() - scenario.robot.goal.position()).norm();
    if (to_goal <= scenario.robot.goal_tolerance) {
      end.reason = EndReason::Goal;
    } else if (collided()) {
      end.reason = EndReason::Collision;
    } else if (global_path.empty()) {
      end.reason = EndReason::NoPath;
    } else if (sensed.time >= scenario.simulation.time_limit - 1e-9) {
      end.reason = EndReason::TimeLimit;
    } else {
      return std::nullopt;
    }
    return end;
  }

  // Completes the sensed step with the planner's output and reports it;
  // unless it ended the episode, runs the physics to the next control step
  // and senses that.
  void act(planner::LocalPlannerOutput output, double planner_ms) {
    record.planner_ms = planner_ms;
    drive.command(output.command);
    record.command = drive.target();
    record.plan = std::move(output.trajectory);
    record.plan_costs = std::move(output.costs);
    record.mode = output.mode;
    record.planner_ok = output.ok;
    metrics.controlStep(record);
    // The first global plan, from the start: the shortest collision-free path.
    if (record.index == 0) metrics.setShortestPath(pathLength(global_path));
    for (auto* o : observers) o->step(record);
    if (ending) {
      ended = true;
      return;
    }
    if (options.progress && record.time - last_progress >= 1.0) {
      options.progress(record.time, scenario.simulation.time_limit);
      last_progress = record.time;
    }
    do {
      physicsStep();
    } while (!clock.isControlStep());
    sense(clock.time());
  }

  void physicsStep() {
    const double dt = clock.timeStep();
    const sim::Pose2 pose = robotPose();
    const sim::Twist twist = drive.step(dt);
    world.setVelocity(robot, drive.worldVelocity(pose.yaw), twist.w);
    crowd.beforePhysics(clock.time(), dt, {pose, world.linearVelocity(robot), scenario.robot.radius});
    world.step();
    crowd.afterPhysics();
    clock.tick();

    metrics.physicsStep(physicsSample(dt));
  }

  // What the metrics read of the world now; dt is the time since the last sample.
  PhysicsSample physicsSample(double dt) const {
    PhysicsSample sample;
    sample.dt = dt;
    sample.robot = robotPose();
    sample.robot_velocity = world.linearVelocity(robot);
    sample.turn_rate = world.angularVelocity(robot);
    for (int i = 0; i < crowd.size(); ++i) {
      sample.humans.push_back({crowd.states()[i].position, crowd.states()[i].velocity, crowd.forces()[i].robot});
    }
    return sample;
  }

  bool collided() const {
    const sim::ContactCounts& c = world.contacts();
    switch (scenario.simulation.end_on_collision) {
      case CollisionRule::Never: return false;
      case CollisionRule::Human: return c.robot_human > 0;
      case CollisionRule::Static: return c.robot_wall > 0;
      case CollisionRule::Any: return c.robot_human > 0 || c.robot_wall > 0;
    }
    return false;
  }
};

Episode::Episode(const Scenario& scenario, const EpisodeOptions& options) {
  StaticMap map = buildStaticMap(scenario);
  sim::DistanceField field(map.grid);
  validatePlacement(scenario, field);
  Scenario effective = scenario;
  // The episode's one generator: first the run's variation, then every
  // step's sensor noise.
  sim::Rng rng(options.seed.value_or(scenario.simulation.seed));
  if (!options.canonical) applyVariation(effective, field, rng);
  if (options.planner) effective.planner.params.profile = *options.planner;
  // The band planner's safe stop brakes over one control period of the clock.
  effective.planner.params.teb.control_period = 1.0 / effective.simulation.control_rate;
  // An unknown profile (from --planner or a sweep) is bad input; a planner
  // that refuses its checked parameters or robot is an internal error.
  const std::string& profile = effective.planner.params.profile;
  if (!planner::isPlannerProfile(profile)) {
    // Named where it was written: the command line's --planner, or the file.
    if (options.planner) throw sim::InputError("--planner", 0, "", planner::unknownPlannerProfileRule(profile));
    throw sim::InputError(scenario.path, 0, "planner.profile", planner::unknownPlannerProfileRule(profile));
  }
  std::unique_ptr<planner::LocalPlanner> local =
      planner::makeLocalPlanner(effective.planner.params, effective.robot.description());

  const std::string hash = resolvedScenarioHash(resolveScenario(scenario, options), map.grid);
  state_ = std::make_unique<State>(effective, options, std::move(map), std::move(field), rng);
  State& s = *state_;
  s.scenario_hash = hash;
  s.local_planner = std::move(local);
  s.robot = s.world.addRobot(effective.robot.start, effective.robot.radius);

  EpisodeInfo& info = s.info;
  info.scenario_name = effective.name;
  info.planner = effective.planner.params.profile;
  info.grid = &s.map.grid;
  info.walls = s.map.wall_polygons;
  info.robot_radius = effective.robot.radius;
  info.human_names = humanNames(effective);
  info.start = effective.robot.start;
  info.goal = effective.robot.goal;
  info.control_period = s.clock.controlPeriod();
  info.render = effective.render;
}

Episode::~Episode() = default;

void Episode::addObserver(EpisodeObserver* observer) { state_->observers.push_back(observer); }

const EpisodeInfo& Episode::info() const { return state_->info; }

Summary Episode::run() {
  start();
  while (!ended()) step();
  return finish();
}

void Episode::start() {
  State& s = *state_;
  LOOKOUT_CHECK(!s.started, "Episode::start: the episode was started already");
  s.started = true;
  s.wall_start = std::chrono::steady_clock::now();
  for (auto* o : s.observers) o->begin(s.info);
  s.metrics.physicsStep(s.physicsSample(0.0));  // the start, before any step
  s.sense(s.clock.time());  // the clock starts on a control step
}

bool Episode::ended() const { return state_->ended; }

const std::optional<EpisodeEnd>& Episode::ending() const { return state_->ending; }

const StepRecord& Episode::sensedStep() const { return state_->record; }

const planner::LocalPlannerInput& Episode::plannerInput() const { return state_->input; }

const Scenario& Episode::scenario() const { return state_->scenario; }

void Episode::step() {
  State& s = *requireSensed("Episode::step");
  const auto start = std::chrono::steady_clock::now();
  planner::LocalPlannerOutput output = s.local_planner->plan(s.input);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  s.act(std::move(output), ms);
}

void Episode::step(const sim::Twist& command) {
  State& s = *requireSensed("Episode::step");
  planner::LocalPlannerOutput output;
  output.command = command;
  s.act(std::move(output), 0.0);
}

Episode::State* Episode::requireSensed(const char* what) {
  LOOKOUT_CHECK(state_->started && !state_->ended,
                std::string(what) + ": no control step is sensed (call start() first, and nothing after the end)");
  return state_.get();
}

Summary Episode::finish() {
  State& s = *state_;
  LOOKOUT_CHECK(s.ended, "Episode::finish: the episode has not ended");
  const Scenario& scenario = s.scenario;
  const EpisodeEnd end = *s.ending;
  for (auto* o : s.observers) o->end(end);
  Summary summary = s.metrics.finish(end, s.world.contacts(), end.reason == EndReason::Goal);
  summary.scenario = scenario.name;
  summary.planner = s.info.planner;
  summary.seed = s.options.seed.value_or(scenario.simulation.seed);
  summary.canonical = s.options.canonical || !scenario.variation.enabled;
  summary.scenario_hash = s.scenario_hash;
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.wall_start).count();
  return summary;
}

}  // namespace lookout::scenarios
