#pragma once
// A local planner written in Python, registered as a planner profile
// (planner/profiles.hpp), so that `lookout.run`, `lookout.sweep` and a
// scenario's `planner.profile` use it like a built-in.
//
// The Python side is one of:
//   a class          instantiated once per episode (fresh state each run);
//   an object        with a plan(obs) method (and, if it has one, reset()
//                    called at the start of each episode);
//   a callable       called as f(obs).
// plan(obs) gets observation()'s dict and returns the command (v, w). The
// planner takes the GIL for each call, so episodes run with the GIL released
// and Python threads may run them in parallel; an exception it raises ends
// the episode and reaches run()'s caller as that exception.

#include <string>

#include <pybind11/pybind11.h>

namespace lookout::python {

// Registers `name`, or replaces what an earlier call registered under it.
// A built-in or C++-registered name is a ValueError. The GIL must be held.
void registerPythonPlanner(const std::string& name, pybind11::object planner, const std::string& description);

// The profile the environment runs under: its planner is never asked to plan
// (the caller gives each command); "python-env" in the summary.
extern const char* const kEnvProfile;
void registerEnvProfile();

}  // namespace lookout::python
