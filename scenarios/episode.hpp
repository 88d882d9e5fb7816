#pragma once
// The episode: wires every layer for one run of a scenario. Physics steps at
// the scenario's time step; sensing, planning and recording at the control
// rate. It ends at the goal, at the time limit, or by the collision rule, and
// reports every recorded step to its observers (log, metrics, renderer).
//
// Determinism: one sim::Rng seeded from the scenario (or --seed) is the only
// source of randomness, and every layer is stepped in a fixed order, so the
// same scenario and seed give the same log bit for bit.

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lookout/scenarios/episode_observer.hpp"
#include "lookout/scenarios/metrics.hpp"
#include "lookout/scenarios/scenario.hpp"

namespace lookout::scenarios {

struct EpisodeOptions {
  std::optional<std::string> planner;    // overrides the scenario's profile
  std::optional<std::uint64_t> seed;     // overrides the scenario's seed
  // Runs the scenario as written, without its `variation:` (the canonical run).
  bool canonical = false;
  // Checked at every control step; when it reads true, run() throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  // Called now and then with the simulated time, for progress display.
  std::function<void(double time, double time_limit)> progress;
};

// Thrown by Episode::run() when EpisodeOptions::cancel was set (Ctrl-C in a sweep).
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("the episode was cancelled") {}
};

// The scenario as the run uses it before the seed's variation: the options'
// planner, seed and canonical applied. Written as a scenario file
// (scenario.resolved.yaml), it runs again as it is and gives the same log.
Scenario resolveScenario(const Scenario& scenario, const EpisodeOptions& options);
// FNV-1a (64 bits, 16 hex digits) of a resolved scenario as a file, without
// the map file's path, and of the occupancy grid it builds.
std::string resolvedScenarioHash(const Scenario& resolved, const sim::OccupancyGrid& grid);

class Episode {
 public:
  // Builds the map, draws the run's variation from the seed (unless
  // options.canonical), then builds the world, the humans and the planner;
  // throws sim::InputError for a scenario that cannot run (a start inside a
  // wall, an unknown planner profile).
  Episode(const Scenario& scenario, const EpisodeOptions& options = {});
  ~Episode();
  Episode(const Episode&) = delete;
  Episode& operator=(const Episode&) = delete;

  // Observers are not owned and must outlive run().
  void addObserver(EpisodeObserver* observer);

  // The whole episode: start(), then step() until ended(), then finish().
  Summary run();

  // Stepping from outside, for a caller that plans itself (the Python
  // environment) or looks at each step. start() senses the first control
  // step; each step() acts on the sensed step with a command, the profile's
  // planner's or the caller's, reports it to the observers and, unless that
  // step ended the episode, runs the physics to the next control step and
  // senses it. ending() is set once the sensed step ends the episode (it is
  // still acted on and recorded, as run() does); after that step, ended()
  // is true and finish() gives the summary. Throws Cancelled as run() does.
  void start();
  void step();                           // the profile's local planner's command
  void step(const sim::Twist& command);  // the caller's, limited by the base as any command
  bool ended() const;
  const std::optional<EpisodeEnd>& ending() const;
  Summary finish();

  // The sensed step (robot, perception, humans; its command once acted on)
  // and what the profile's planner is given for it (the input's global path
  // lives as long as the step).
  const StepRecord& sensedStep() const;
  const planner::LocalPlannerInput& plannerInput() const;

  const EpisodeInfo& info() const;
  // The scenario as this episode runs it: the run's variation and the
  // options applied.
  const Scenario& scenario() const;

 private:
  struct State;
  State* requireSensed(const char* what);
  std::unique_ptr<State> state_;
};

}  // namespace lookout::scenarios
