#include "python_planner.hpp"

#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>

#include "lookout/planner/profiles.hpp"
#include "observation.hpp"

namespace lookout::python {

namespace py = pybind11;

const char* const kEnvProfile = "python-env";

namespace {

// A Python object owned from C++ code that may run without the GIL and
// outlive the interpreter: released under the GIL, or let go at exit.
class Held {
 public:
  explicit Held(py::object object) : object_(std::move(object)) {}
  ~Held() { reset(py::object()); }
  Held(const Held&) = delete;
  Held& operator=(const Held&) = delete;

  // The GIL must be held.
  const py::object& get() const { return object_; }
  void reset(py::object object) {
    if (!Py_IsInitialized()) {
      object_.release();  // the interpreter is gone: nothing left to free it with
      return;
    }
    py::gil_scoped_acquire gil;
    object_ = std::move(object);
  }

 private:
  py::object object_;
};

class PythonPlanner : public planner::LocalPlanner {
 public:
  PythonPlanner(std::string name, py::object plan) : name_(std::move(name)), plan_(std::move(plan)) {}

  planner::LocalPlannerOutput plan(const planner::LocalPlannerInput& input) override {
    py::gil_scoped_acquire gil;
    const py::object result = plan_.get()(observation(input));
    planner::LocalPlannerOutput output;
    output.command = command(result);
    return output;
  }

  std::string name() const override { return name_; }

 private:
  planner::Twist command(const py::object& result) const {
    if (!py::isinstance<py::sequence>(result) || py::len(result) != 2) {
      throw py::type_error("planner '" + name_ + "' returned " + py::str(py::repr(result)).cast<std::string>() +
                           "; expected the command (v, w)");
    }
    const auto values = result.cast<py::sequence>();
    const planner::Twist twist{values[0].cast<double>(), values[1].cast<double>()};
    if (!std::isfinite(twist.v) || !std::isfinite(twist.w)) {
      throw py::value_error("planner '" + name_ + "' returned " + py::str(py::repr(result)).cast<std::string>() +
                            "; the command (v, w) must be finite");
    }
    return twist;
  }

  std::string name_;
  Held plan_;
};

// The callable that plans, from what was registered: a class is made anew.
py::object planFunction(const py::object& registered) {
  py::object planner = registered;
  if (py::isinstance<py::type>(registered)) planner = registered();
  if (!py::hasattr(planner, "plan")) return planner;
  if (py::hasattr(planner, "reset")) planner.attr("reset")();
  return planner.attr("plan");
}

std::map<std::string, std::shared_ptr<Held>>& registered() {
  static auto* planners = new std::map<std::string, std::shared_ptr<Held>>();  // lives to the exit
  return *planners;
}

}  // namespace

void registerPythonPlanner(const std::string& name, py::object planner, const std::string& description) {
  if (!py::hasattr(planner, "plan") && !PyCallable_Check(planner.ptr())) {
    throw py::type_error("register_planner('" + name + "'): give a callable plan(obs) -> (v, w), "
                         "an object with a plan method, or a class of them");
  }
  auto& planners = registered();
  const auto known = planners.find(name);
  if (known != planners.end()) {
    known->second->reset(std::move(planner));
    return;
  }
  if (planner::isPlannerProfile(name)) {
    throw py::value_error("register_planner: '" + name + "' is a profile of Lookout's own; choose another name");
  }
  auto held = std::make_shared<Held>(std::move(planner));
  planners[name] = held;
  planner::registerPlannerProfile(
      name, description,
      [name, held](const planner::PlannerParams&, const sim::RobotDescription&)
          -> std::unique_ptr<planner::LocalPlanner> {
        py::gil_scoped_acquire gil;
        return std::make_unique<PythonPlanner>(name, planFunction(held->get()));
      });
}

void registerEnvProfile() {
  if (planner::isPlannerProfile(kEnvProfile)) return;
  planner::registerPlannerProfile(
      kEnvProfile, "driven from Python, one command per step (lookout.Env)",
      [](const planner::PlannerParams&, const sim::RobotDescription&) -> std::unique_ptr<planner::LocalPlanner> {
        struct Driven : planner::LocalPlanner {
          planner::LocalPlannerOutput plan(const planner::LocalPlannerInput&) override {
            throw std::logic_error("the python-env profile takes its commands from lookout.Env.step");
          }
          std::string name() const override { return kEnvProfile; }
        };
        return std::make_unique<Driven>();
      });
}

}  // namespace lookout::python
