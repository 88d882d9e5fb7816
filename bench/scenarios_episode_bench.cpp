// Real-time factor of episodes, headless, on one core: simulated seconds per
// second of this thread's CPU time, reported as the counter "rtf" (CPU time,
// so that other work on a shared machine does not count; pin with taskset).
//   PhysicsAndHumans: the Box2D world and the humans alone (no sensing or
//     planning), the door scenario's map with its human walking a loop.
//   DoorEpisode/<profile>: the whole door scenario with that planner (canonical run).
//   HospitalEpisode/<profile>: one robot along the hospital section's
//     corridor (bench/scenarios/hospital.yaml, the map in ../shared/maps),
//     nobody else: the Stage peer's map (bench/peers/), with the full scan
//     and the map scan that every profile senses.
//   HospitalEpisodeStagesLaser/simple: the same with the peer's one laser
//     and no detectors (the map scan and Algorithm 1 off).

#include <benchmark/benchmark.h>


#include "lookout/agents/crowd.hpp"
#include "lookout/planner/global/global_planner.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/world.hpp"

#include "thread_time.hpp"

namespace {

using namespace lookout;

using bench::threadSeconds;

std::string doorPath() { return std::string(LOOKOUT_SOURCE_DIR) + "/scenarios/library/door.yaml"; }

void PhysicsAndHumans(benchmark::State& state) {
  scenarios::Scenario scenario = scenarios::loadScenario(doorPath());
  // The human walks a loop around the far room for the whole run.
  agents::HumanConfig& human = scenario.humans[0];
  human.trigger = {};
  human.route = {{{8.0, 0.8}, 0.0}, {{10.8, 0.8}, 0.0}, {{10.8, 5.2}, 0.0}, {{8.0, 5.2}, 0.0}};
  human.loop = true;
  const scenarios::StaticMap map = scenarios::buildStaticMap(scenario);
  const sim::DistanceField field(map.grid);
  const double simulated = 20.0;  // s per iteration
  double cpu = 0.0;
  for (auto _ : state) {
    sim::World world({scenario.simulation.time_step}, map.map_file_grid, map.wall_polygons);
    const sim::BodyId robot = world.addRobot(scenario.robot.start, scenario.robot.radius);
    agents::Crowd crowd(scenario.humans, world, field);
    const double start = threadSeconds();
    const double dt = scenario.simulation.time_step;
    for (int i = 0; i * dt < simulated; ++i) {
      world.setVelocity(robot, {0.3, 0.0}, 0.0);
      crowd.beforePhysics(world.time(), dt, {world.pose(robot), world.linearVelocity(robot), 0.34});
      world.step();
      crowd.afterPhysics();
    }
    cpu += threadSeconds() - start;
  }
  state.counters["rtf"] = simulated * state.iterations() / cpu;
}
BENCHMARK(PhysicsAndHumans)->Unit(benchmark::kMillisecond);

// The global planner's faster settings (issue 15): the goal field, and a
// replan only when the robot is 0.5 m off the path or 10 s after the last.
void useFastGlobalPlanning(scenarios::Scenario& scenario) {
  planner::GlobalPlannerConfig& global = scenario.planner.params.global;
  global.search = planner::GlobalSearch::GoalField;
  global.replan_stray_distance = 0.5;
  global.replan_safety_period = 10.0;
}

// Stage's one laser (bench/peers/stage_hospital.sh: 270 deg, 1081 rays, 7 m)
// and no detectors: Lookout's full scan given that laser's layout (its noise
// kept), the map scan and Algorithm 1 off, as Stage has neither.
void useStagesLaserOnly(scenarios::Scenario& scenario) {
  perception::PerceptionConfig& perceiving = scenario.robot.perception;
  perceiving.enable_invisible = false;
  perceiving.lidar.rays = 1081;
  perceiving.lidar.fov = 270.0 * sim::kPi / 180.0;
  perceiving.lidar.range_max = 7.0;
}

enum class Variant { AsWritten, FastGlobal, StagesLaserOnly };

void runEpisodes(benchmark::State& state, const std::string& path, const std::string& profile,
                 Variant variant = Variant::AsWritten) {
  scenarios::Scenario scenario = scenarios::loadScenario(path);
  if (variant == Variant::FastGlobal) useFastGlobalPlanning(scenario);
  if (variant == Variant::StagesLaserOnly) useStagesLaserOnly(scenario);
  scenarios::EpisodeOptions options;
  options.planner = profile;
  options.canonical = true;  // the scenario as written, as when these figures were first taken
  double simulated = 0.0;
  double cpu = 0.0;
  for (auto _ : state) {
    scenarios::Episode episode(scenario, options);
    const double start = threadSeconds();
    const scenarios::Summary summary = episode.run();
    cpu += threadSeconds() - start;
    simulated += summary.sim_time_s;
    if (!summary.reached_goal) state.SkipWithError("the scenario did not reach its goal");
  }
  state.counters["rtf"] = simulated / cpu;
}

void DoorEpisode(benchmark::State& state, const std::string& profile) { runEpisodes(state, doorPath(), profile); }

std::string hospitalPath() { return std::string(LOOKOUT_SOURCE_DIR) + "/bench/scenarios/hospital.yaml"; }

void HospitalEpisode(benchmark::State& state, const std::string& profile) { runEpisodes(state, hospitalPath(), profile); }

// The same with the goal field and replanning only off the path.
void HospitalEpisodeFastGlobal(benchmark::State& state, const std::string& profile) {
  runEpisodes(state, hospitalPath(), profile, Variant::FastGlobal);
}

// With Stage's one laser and no detectors (the peer's sensing, like for like).
void HospitalEpisodeStagesLaser(benchmark::State& state, const std::string& profile) {
  runEpisodes(state, hospitalPath(), profile, Variant::StagesLaserOnly);
}

void DoorEpisodeFastGlobal(benchmark::State& state, const std::string& profile) {
  runEpisodes(state, doorPath(), profile, Variant::FastGlobal);
}
BENCHMARK_CAPTURE(DoorEpisode, simple, std::string("simple"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DoorEpisode, smb, std::string("smb"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DoorEpisode, cohan, std::string("cohan"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DoorEpisode, cohan_invisible, std::string("cohan-invisible"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(HospitalEpisode, simple, std::string("simple"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(HospitalEpisode, cohan_invisible, std::string("cohan-invisible"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(HospitalEpisodeStagesLaser, simple, std::string("simple"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(HospitalEpisodeFastGlobal, simple, std::string("simple"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(HospitalEpisodeFastGlobal, cohan_invisible, std::string("cohan-invisible"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DoorEpisodeFastGlobal, simple, std::string("simple"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DoorEpisodeFastGlobal, cohan_invisible, std::string("cohan-invisible"))
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
