// People in O(N): the crowd's step (social forces, routes, Box2D) with n
// people at a fixed density (one per 2 m^2, the room grows with n: 10 people
// in a 4.5 m square, 500 in a 31.6 m one), walking loops between the room's
// left and right sides along their rows. Counter us_per_person: CPU time of
// one step (beforePhysics, world.step, afterPhysics) per person; linear cost
// means a flat us_per_person. <cutoff 0>: every pair; 5 (the defaults): the
// pair force cut off at 5 m (human_cutoff), neighbours through the grid, and
// the walls' at 1.5 m (wall_cutoff). Counter within_5m: others within 5 m of
// a person, on average, at the end of the run.
//
// Every run times the same 1000 steps (10 simulated seconds after the 2 s
// warm-up): the crowd bunches up as it walks (at 200 people, 34 others within
// 5 m before 40 s, 84 at 120 s), so a benchmark that ran as many steps as fit
// in its time would measure a denser crowd for faster code.

#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "lookout/agents/crowd.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/fnv1a.hpp"
#include "lookout/sim/occupancy_grid.hpp"
#include "lookout/sim/world.hpp"
#include "thread_time.hpp"

namespace {

using namespace lookout;

void CrowdStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double cutoff = static_cast<double>(state.range(1));
  const double side = std::sqrt(2.0 * n);  // m, one person per 2 m^2
  const double resolution = 0.05;
  const int cells = static_cast<int>(std::ceil(side / resolution)) + 8;  // 0.2 m of wall all round
  sim::OccupancyGrid grid(cells, cells, resolution, sim::Vec2(-0.2, -0.2), sim::Cell::Free);
  for (int i = 0; i < cells; ++i) {
    for (int k = 0; k < 4; ++k) {
      grid.set(i, k, sim::Cell::Occupied);
      grid.set(i, cells - 1 - k, sim::Cell::Occupied);
      grid.set(k, i, sim::Cell::Occupied);
      grid.set(cells - 1 - k, i, sim::Cell::Occupied);
    }
  }
  const sim::DistanceField field(grid);

  // A lattice of start points, 1.41 m apart; each walks its row to and fro,
  // odd rows starting leftwards, so that neighbouring rows pass each other.
  const int per_row = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double spacing = side / per_row;
  std::vector<agents::HumanConfig> humans;
  for (int i = 0; i < n; ++i) {
    agents::HumanConfig h;
    h.name = "h" + std::to_string(i);
    const int row = i / per_row;
    h.start = sim::Vec2((i % per_row + 0.5) * spacing, (row + 0.5) * spacing);
    const sim::Vec2 left(0.6, h.start.y());
    const sim::Vec2 right(side - 0.6, h.start.y());
    h.route = row % 2 == 0 ? std::vector<agents::Waypoint>{{right, 0.0}, {left, 0.0}}
                           : std::vector<agents::Waypoint>{{left, 0.0}, {right, 0.0}};
    h.loop = true;
    h.social.human_cutoff = cutoff;
    h.social.wall_cutoff = cutoff > 0.0 ? 1.5 : 0.0;
    humans.push_back(h);
  }

  sim::World world({0.01}, grid, {});
  agents::Crowd crowd(humans, world, field);
  const agents::RobotView robot{{-100.0, -100.0, 0.0}, sim::Vec2::Zero(), 0.34};  // far away
  for (int i = 0; i < 200; ++i) {  // 2 s to get everyone walking
    crowd.beforePhysics(world.time(), 0.01, robot);
    world.step();
    crowd.afterPhysics();
  }
  // The clock is read around the whole loop, not around each step: reading
  // this thread's CPU time is a system call (1.6 us on the 2-core VM), and
  // one of them fell inside each timed step, 15 % of a 10-person step.
  const double start = bench::threadSeconds();
  for (auto _ : state) {
    crowd.beforePhysics(world.time(), 0.01, robot);
    world.step();
    crowd.afterPhysics();
  }
  const double cpu = bench::threadSeconds() - start;
  state.counters["us_per_person"] = 1e6 * cpu / (static_cast<double>(state.iterations()) * n);

  // How many others each person has within 5 m at the end (the pair terms
  // summed with the cut-off): a room smaller than the 5 m disc has fewer.
  long long pairs = 0;
  for (const agents::HumanState& a : crowd.states()) {
    for (const agents::HumanState& b : crowd.states()) pairs += (a.position - b.position).norm() <= 5.0 ? 1 : 0;
  }
  state.counters["within_5m"] = static_cast<double>(pairs - n) / n;

  // The final positions' bits, hashed: equal across two builds when they
  // walked the crowd bit for bit alike.
  sim::Fnv1a hash;
  for (const agents::HumanState& a : crowd.states()) hash.add(a.position.data(), 2 * sizeof(double));
  state.counters["positions_hash"] = static_cast<double>(hash.value() >> 12);  // 52 bits: exact in a double
}
BENCHMARK(CrowdStep)
    ->ArgsProduct({{10, 50, 100, 200, 500}, {0, 5}})
    ->ArgNames({"n", "cutoff"})
    ->Iterations(1000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
