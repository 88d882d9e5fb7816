// The compiled part of the Python package lookout (lookout/__init__.py
// gathers it with the pure-Python parts): run, sweep, the environment's core,
// planner registration, and Lookout's InputError as lookout.InputError.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "env_bindings.hpp"
#include "lookout/planner/profiles.hpp"
#include "lookout/scenarios/version.hpp"
#include "lookout/sim/input_error.hpp"
#include "python_planner.hpp"
#include "run_bindings.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_lookout, m) {
  m.doc() = "Lookout, a 2D social-navigation simulator: episodes, sweeps and a step-wise environment";
  m.attr("__version__") = lookout::scenarios::lookoutVersion();

  // Bad input carries Lookout's message (file, line, key, rule) and its
  // parts as attributes; it is a ValueError.
  static py::exception<lookout::sim::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const lookout::sim::InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(input_error)(e.what());
      error.attr("file") = e.file();
      error.attr("line") = e.line();
      error.attr("key") = e.key();
      error.attr("rule") = e.rule();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });

  lookout::python::registerEnvProfile();
  lookout::python::bindRun(m);
  lookout::python::bindEnv(m);
  m.def("register_planner", &lookout::python::registerPythonPlanner, py::arg("name"), py::arg("planner"),
        py::arg("description") = "a planner written in Python",
        "Registers a Python planner as a profile that run, sweep and scenario files can name:\n"
        "a callable plan(obs) -> (v, w), an object with plan(obs) (and reset()), or a class of\n"
        "them (one instance per episode). Registering the same name again replaces it.");
  m.def("planners", &lookout::planner::plannerProfileNames, "The known planner profiles' names.");
}
