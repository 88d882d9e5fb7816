// Real-time factor of episodes, headless, on one core: simulated seconds per
// second of this thread's CPU time, reported as the counter "rtf" (CPU time,
// so that other work on a shared machine does not count; pin with taskset).
//   PhysicsAndHumans: the Box2D world and the humans alone (no sensing or
//     planning), the door scenario's map with its human walking a loop.
//   DoorEpisode/<profile>: the whole door scenario with that planner (canonical run).

#include <benchmark/benchmark.h>


#include "agents/crowd.hpp"
#include "scenarios/episode.hpp"
#include "scenarios/scenario_loader.hpp"
#include "sim/distance_field.hpp"
#include "sim/world.hpp"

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

void DoorEpisode(benchmark::State& state, const std::string& profile) {
  const scenarios::Scenario scenario = scenarios::loadScenario(doorPath());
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
    if (!summary.reached_goal) state.SkipWithError("the door scenario did not reach its goal");
  }
  state.counters["rtf"] = simulated / cpu;
}
BENCHMARK_CAPTURE(DoorEpisode, simple, std::string("simple"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DoorEpisode, smb, std::string("smb"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DoorEpisode, cohan, std::string("cohan"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(DoorEpisode, cohan_invisible, std::string("cohan-invisible"))->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
