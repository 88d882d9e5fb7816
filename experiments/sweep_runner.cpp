#include "lookout/experiments/sweep_runner.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "lookout/sim/text_file.hpp"
#include "lookout/render/plot_observer.hpp"
#include "lookout/render/render_observer.hpp"
#include "lookout/scenarios/csv_log.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "lookout/sim/distance_field.hpp"
#include "lookout/sim/input_error.hpp"
#include "lookout/sim/rng.hpp"

namespace lookout::experiments {

namespace fs = std::filesystem;

namespace {

std::string scenarioHash(const scenarios::Scenario& scenario) {
  std::string hash = fileHash(scenario.path);
  if (!scenario.map.file.empty()) hash += "-" + fileHash(scenario.map.file);
  return hash;
}

std::vector<scenarios::Override> overridesOf(const SweepSpec& spec, const GridPoint& point) {
  std::vector<scenarios::Override> overrides;
  for (size_t i = 0; i < point.size(); ++i) {
    overrides.push_back({point[i].first, point[i].second, spec.grid[i].file, spec.grid[i].line});
  }
  return overrides;
}

// Passes an observer's calls on while holding the GL lock: the renderer's
// OSMesa contexts are drawn one thread at a time.
class LockedObserver : public scenarios::EpisodeObserver {
 public:
  LockedObserver(scenarios::EpisodeObserver& inner, std::mutex& lock) : inner_(inner), lock_(lock) {}
  void begin(const scenarios::EpisodeInfo& info) override {
    std::lock_guard<std::mutex> hold(lock_);
    inner_.begin(info);
  }
  void step(const scenarios::StepRecord& record) override {
    std::lock_guard<std::mutex> hold(lock_);
    inner_.step(record);
  }
  void end(const scenarios::EpisodeEnd& end) override {
    std::lock_guard<std::mutex> hold(lock_);
    inner_.end(end);
  }

 private:
  scenarios::EpisodeObserver& inner_;
  std::mutex& lock_;
};

struct Worker {
  const LoadedSweep& sweep;
  const fs::path dir;
  const SweepOptions& options;
  std::mutex& gl_lock;

  // One run, its folder written whole: summary.json last, since its
  // presence marks the run complete. Returns the failure message, or "".
  std::string run(const RunKey& key) const {
    const fs::path folder = dir / runFolder(sweep.plan, key);
    fs::remove_all(folder);
    fs::create_directories(folder);
    try {
      scenarios::EpisodeOptions episode_options;
      episode_options.planner = key.profile;
      episode_options.seed = key.seed;
      episode_options.canonical = sweep.plan.canonical;
      episode_options.cancel = options.cancel;
      scenarios::Episode episode(sweep.scenarios[key.scenario][key.point], episode_options);
      scenarios::CsvLog log((folder / "log.csv").string());
      episode.addObserver(&log);
      render::PlotObserver plots;
      if (options.run_plots) episode.addObserver(&plots);
      render::RenderOutputs outputs;
      if (options.videos) outputs.video_path = (folder / "video.mp4").string();
      render::RenderObserver video(outputs);
      LockedObserver locked_video(video, gl_lock);
      if (options.videos) episode.addObserver(&locked_video);
      const scenarios::Summary summary = episode.run();
      if (options.run_plots) plots.write(folder.string());  // Cairo, no GL: no lock needed
      scenarios::writeSummaryJson(summary, (folder / "summary.json").string());
      return "";
    } catch (const scenarios::Cancelled&) {
      fs::remove_all(folder);
      throw;
    } catch (const std::exception& e) {
      fs::remove_all(folder);
      fs::create_directories(folder);
      sim::writeTextFile((folder / "error.txt").string(), std::string(e.what()) + "\n");
      return e.what();
    }
  }
};

void checkOrWritePlan(const SweepPlan& plan, const Shard& shard, const fs::path& dir) {
  const fs::path file = dir / "sweep.json";
  if (fs::exists(file)) {
    const auto [old_plan, old_shard] = readPlanJson(file.string());
    if (!samePlan(old_plan, plan) || old_shard.index != shard.index || old_shard.count != shard.count) {
      throw sim::InputError(file.string(), 0, "--out",
                            "this folder holds another sweep (other scenarios, scenario files, profiles, seeds, "
                            "grid or shard); give a new --out, or remove the folder to start again");
    }
    return;
  }
  sim::writeTextFile(file.string(), planJson(plan, shard));
}

// Each seed's variation drawn once now, so that a start disc with no clear
// place at some seed is bad input before the sweep, not a failed run in it.
void checkVariation(const scenarios::Scenario& scenario, const std::vector<std::uint64_t>& seeds, bool canonical) {
  if (canonical || !scenario.variation.enabled) return;
  const scenarios::StaticMap map = scenarios::buildStaticMap(scenario);
  const sim::DistanceField field(map.grid);
  for (std::uint64_t seed : seeds) {
    scenarios::Scenario varied = scenario;
    sim::Rng rng(seed);
    try {
      scenarios::applyVariation(varied, field, rng);
    } catch (const sim::InputError& e) {
      throw sim::InputError(e.file(), e.line(), e.key(), "at seed " + std::to_string(seed) + ": " + e.rule());
    }
  }
}

}  // namespace

LoadedSweep loadSweep(const SweepSpec& spec) {
  checkSpec(spec, "lookout sweep");
  LoadedSweep sweep;
  SweepPlan& plan = sweep.plan;
  for (const auto& axis : spec.grid) plan.grid.push_back({axis.key, axis.values});
  plan.seeds = spec.seeds;
  plan.canonical = spec.canonical;
  const std::vector<GridPoint> points = plan.points();
  std::set<std::string> names;
  for (const auto& file : spec.scenarios) {
    const scenarios::Scenario base = scenarios::loadScenario(file);
    if (!names.insert(base.name).second) {
      throw sim::InputError(file, 0, "name", "two scenarios of the sweep are named '" + base.name + "'");
    }
    PlannedScenario planned{base.name, file, scenarioHash(base), spec.profiles};
    if (planned.profiles.empty()) planned.profiles = {base.planner.params.profile};
    std::vector<scenarios::Scenario> at_points;
    for (const auto& point : points) {
      scenarios::Scenario scenario = scenarios::loadScenario(file, overridesOf(spec, point));
      // Every profile must be able to start here (a start inside a wall,
      // a band planner that refuses its parameters): found now, not mid-sweep.
      for (const auto& profile : planned.profiles) {
        scenarios::EpisodeOptions check;
        check.planner = profile;
        check.canonical = true;
        scenarios::Episode episode(scenario, check);
      }
      checkVariation(scenario, spec.seeds, spec.canonical);
      at_points.push_back(std::move(scenario));
    }
    plan.scenarios.push_back(std::move(planned));
    sweep.scenarios.push_back(std::move(at_points));
  }
  return sweep;
}

SweepOutcome runSweep(const LoadedSweep& sweep, const std::string& dir_text, const SweepOptions& options) {
  const fs::path dir(dir_text);
  std::error_code error;
  fs::create_directories(dir, error);
  if (!fs::is_directory(dir)) {
    throw sim::InputError(dir_text, 0, "--out", "cannot create the output folder: " + error.message());
  }
  checkOrWritePlan(sweep.plan, options.shard, dir);

  SweepOutcome outcome;
  std::vector<RunKey> todo;
  for (const auto& key : sweep.plan.runs()) {
    if (!options.shard.contains(key.index)) continue;
    ++outcome.progress.total;
    if (fs::exists(dir / runFolder(sweep.plan, key) / "summary.json")) {
      ++outcome.progress.skipped;
    } else {
      todo.push_back(key);
    }
  }

  std::mutex gl_lock, report_lock;
  std::atomic<size_t> next{0};
  std::atomic<bool> cancelled{false};
  std::map<int, std::string> failures;
  const Worker worker{sweep, dir, options, gl_lock};
  const auto work = [&] {
    for (size_t i = next++; i < todo.size(); i = next++) {
      if (cancelled || (options.cancel != nullptr && *options.cancel)) {
        cancelled = true;
        return;
      }
      std::string failure;
      try {
        failure = worker.run(todo[i]);
      } catch (const scenarios::Cancelled&) {
        cancelled = true;
        return;
      }
      std::lock_guard<std::mutex> hold(report_lock);
      ++outcome.progress.done;
      if (!failure.empty()) {
        ++outcome.progress.failed;
        failures[todo[i].index] = runFolder(sweep.plan, todo[i]) + ": " + failure;
      }
      if (options.progress) options.progress(outcome.progress);
    }
  };
  const int jobs = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(work);
  work();
  for (auto& t : threads) t.join();

  outcome.cancelled = cancelled;
  for (const auto& [index, message] : failures) outcome.failures.push_back(message);
  return outcome;
}

}  // namespace lookout::experiments
