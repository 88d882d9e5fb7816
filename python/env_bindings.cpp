#include "env_bindings.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <pybind11/stl.h>

#include "lookout/scenarios/episode.hpp"
#include "lookout/scenarios/metrics.hpp"
#include "lookout/scenarios/scenario_loader.hpp"
#include "observation.hpp"
#include "python_planner.hpp"
#include "run_bindings.hpp"

namespace lookout::python {

namespace py = pybind11;

namespace {

class EnvCore {
 public:
  EnvCore(const std::string& scenario, bool canonical, const py::object& set)
      : scenario_(scenarios::loadScenario(scenario, overridesOf(set, "lookout.Env"))), canonical_(canonical) {}

  // A new episode with this seed (the scenario's own when None); its first
  // control step's observation and info.
  py::tuple reset(std::optional<std::uint64_t> seed) {
    scenarios::EpisodeOptions options;
    options.planner = kEnvProfile;
    options.seed = seed;
    options.canonical = canonical_;
    summary_.reset();
    {
      py::gil_scoped_release release;
      episode_.reset();
      episode_ = std::make_unique<scenarios::Episode>(scenario_, options);
      episode_->start();
    }
    return py::make_tuple(observation(episode_->plannerInput()), info());
  }

  // Acts on the sensed step with (v, w) and senses the next: its
  // observation, whether it ends the episode, and the info (with the
  // summary at the end). The step that ends the episode is recorded with
  // the same command, as run() records its last step with a plan.
  py::tuple step(double v, double w) {
    if (!episode_ || episode_->ended()) throw std::logic_error("lookout.Env: call reset() before step(), and after an end");
    {
      py::gil_scoped_release release;
      episode_->step(sim::Twist{v, w});
      if (!episode_->ended() && episode_->ending()) episode_->step(sim::Twist{v, w});
      if (episode_->ended()) summary_ = scenarios::summaryJson(episode_->finish());
    }
    return py::make_tuple(observation(episode_->plannerInput()), info());
  }

  // What does not change in an episode: the limits, the goal, the times.
  py::dict spec() const {
    const scenarios::Scenario& s = episode_ ? episode_->scenario() : scenario_;
    const sim::DiffDriveLimits& limits = s.robot.limits;
    py::dict d;
    d["name"] = s.name;
    d["seed"] = s.simulation.seed;
    d["time_limit"] = s.simulation.time_limit;
    d["control_period"] = 1.0 / s.simulation.control_rate;
    d["time_step"] = s.simulation.time_step;
    d["robot_radius"] = s.robot.radius;
    d["goal_tolerance"] = s.robot.goal_tolerance;
    d["max_forward"] = limits.max_forward;
    d["max_backward"] = limits.max_backward;
    d["max_turn"] = limits.max_turn;
    d["max_linear_accel"] = limits.max_linear_accel;
    d["max_angular_accel"] = limits.max_angular_accel;
    return d;
  }

 private:
  py::dict info() const {
    const scenarios::StepRecord& sensed = episode_->sensedStep();
    py::dict d;
    d["time"] = sensed.time;
    d["step"] = sensed.index;
    d["passage"] = perception::passageName(sensed.perception.passage.kind);
    d["collisions_human"] = sensed.contacts.robot_human;
    d["collisions_static"] = sensed.contacts.robot_wall;
    const auto& ending = episode_->ending();
    d["end_reason"] = ending ? py::object(py::str(scenarios::endReasonName(ending->reason))) : py::object(py::none());
    if (summary_) d["summary"] = summaryDict(*summary_);
    return d;
  }

  scenarios::Scenario scenario_;
  bool canonical_;
  std::unique_ptr<scenarios::Episode> episode_;
  std::optional<std::string> summary_;
};

}  // namespace

void bindEnv(py::module_& m) {
  py::class_<EnvCore>(m, "_EnvCore")
      .def(py::init<const std::string&, bool, const py::object&>(), py::arg("scenario"), py::arg("canonical"),
           py::arg("set"))
      .def("reset", &EnvCore::reset, py::arg("seed"))
      .def("step", &EnvCore::step, py::arg("v"), py::arg("w"))
      .def("spec", &EnvCore::spec);
}

}  // namespace lookout::python
