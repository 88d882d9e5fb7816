#include "run_bindings.hpp"

#include <cstdint>
#include <optional>

#include <pybind11/stl.h>

#include "lookout/experiments/run_results.hpp"
#include "lookout/experiments/sweep_outputs.hpp"
#include "lookout/experiments/sweep_runner.hpp"
#include "lookout/experiments/sweep_spec.hpp"
#include "lookout/planner/profiles.hpp"
#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/metrics.hpp"
#include "lookout/sim/input_error.hpp"

namespace lookout::python {

namespace py = pybind11;

std::vector<scenarios::Override> overridesOf(const py::object& set, const std::string& where) {
  std::vector<scenarios::Override> overrides;
  if (set.is_none()) return overrides;
  const py::object dumps = py::module_::import("json").attr("dumps");
  for (const auto& item : set.cast<py::dict>()) {
    const py::handle value = item.second;
    const std::string text = py::isinstance<py::str>(value) ? value.cast<std::string>()
                                                            : dumps(value).cast<std::string>();
    overrides.push_back({py::str(item.first).cast<std::string>(), text, where + " set=", 0});
  }
  return overrides;
}

void checkProfile(const std::string& profile, const std::string& where) {
  if (!planner::isPlannerProfile(profile)) {
    throw sim::InputError(where, 0, "planner", planner::unknownPlannerProfileRule(profile));
  }
}

py::object summaryDict(const std::string& json) { return py::module_::import("json").attr("loads")(json); }

namespace {

// Ctrl-C reaches a run started from the main thread once a simulated second:
// the episode is given up and KeyboardInterrupt raised.
void checkSignals(double, double) {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

py::object run(const std::string& scenario, const std::optional<std::string>& planner,
               std::optional<std::uint64_t> seed, bool canonical, const py::object& set) {
  const auto overrides = overridesOf(set, "lookout.run");
  if (planner) checkProfile(*planner, "lookout.run");
  scenarios::EpisodeOptions options;
  options.planner = planner;
  options.seed = seed;
  options.canonical = canonical;
  options.progress = checkSignals;
  std::string json;
  {
    py::gil_scoped_release release;
    scenarios::Episode episode(scenarios::loadScenario(scenario, overrides), options);
    json = scenarios::summaryJson(episode.run());
  }
  return summaryDict(json);
}

// One row of the sweep: the run's key and folder, then every metric of its
// summary.json (booleans as 0 and 1, null as None).
py::dict row(const experiments::SweepPlan& plan, const experiments::RunResult& result) {
  py::dict r;
  r["index"] = result.key.index;
  r["scenario"] = plan.scenarios[static_cast<size_t>(result.key.scenario)].name;
  r["profile"] = result.key.profile;
  py::dict point;
  for (const auto& [key, value] : plan.point(result.key.point)) point[py::str(key)] = value;
  r["point"] = point;
  r["seed"] = result.key.seed;
  r["folder"] = experiments::runFolder(plan, result.key);
  r["complete"] = result.complete;
  r["failed"] = result.failed;
  r["error"] = result.error;
  r["end_reason"] = result.end_reason;
  for (const auto& [name, value] : result.metrics) {
    if (value) {
      r[py::str(name)] = *value;
    } else {
      r[py::str(name)] = py::none();
    }
  }
  return r;
}

std::vector<std::uint64_t> seedsOf(const py::object& seeds) {
  if (py::isinstance<py::str>(seeds)) return experiments::parseSeeds(seeds.cast<std::string>(), "lookout.sweep seeds=");
  if (py::isinstance<py::int_>(seeds)) return {seeds.cast<std::uint64_t>()};
  return seeds.cast<std::vector<std::uint64_t>>();
}

std::vector<experiments::GridAxis> gridOf(const py::object& grid) {
  std::vector<experiments::GridAxis> axes;
  if (grid.is_none()) return axes;
  const py::object dumps = py::module_::import("json").attr("dumps");
  for (const auto& item : grid.cast<py::dict>()) {
    experiments::GridAxis axis;
    axis.key = py::str(item.first).cast<std::string>();
    axis.file = "lookout.sweep grid=";
    for (const auto& value : item.second.cast<py::sequence>()) {
      axis.values.push_back(py::isinstance<py::str>(value) ? value.cast<std::string>()
                                                           : dumps(value).cast<std::string>());
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

py::list sweep(const std::vector<std::string>& scenario_files, const std::vector<std::string>& planners,
               const py::object& seeds, const py::object& grid, bool canonical, int jobs, const std::string& out,
               bool plots) {
  experiments::SweepSpec spec;
  spec.scenarios = scenario_files;
  spec.profiles = planners;
  spec.seeds = seedsOf(seeds);
  spec.grid = gridOf(grid);
  spec.canonical = canonical;
  experiments::SweepOptions options;
  options.jobs = std::max(1, jobs);
  experiments::LoadedSweep loaded;
  std::vector<experiments::RunResult> results;
  {
    py::gil_scoped_release release;
    loaded = experiments::loadSweep(spec);
    (void)experiments::runSweep(loaded, out, options);
    results = experiments::readResults(loaded.plan, out);
    (void)experiments::writeSweepOutputs(loaded.plan, results, out, plots);
  }
  py::list rows;
  for (const auto& result : results) rows.append(row(loaded.plan, result));
  return rows;
}

}  // namespace

void bindRun(py::module_& m) {
  m.def("run", &run, py::arg("scenario"), py::arg("planner") = py::none(), py::arg("seed") = py::none(),
        py::arg("canonical") = false, py::arg("set") = py::none(),
        "Runs one episode of a scenario file and returns its summary.json as a dict (the numbers\n"
        "`lookout run --json` prints). planner: a profile name (built-in or registered); seed: the\n"
        "episode's seed (default the scenario's); canonical: no variation drawn from the seed;\n"
        "set: {dotted key: value} as --set. The GIL is released while the episode runs.");
  m.def("_sweep", &sweep, py::arg("scenarios"), py::arg("planners"), py::arg("seeds"), py::arg("grid"),
        py::arg("canonical"), py::arg("jobs"), py::arg("out"), py::arg("plots"));
}

}  // namespace lookout::python
