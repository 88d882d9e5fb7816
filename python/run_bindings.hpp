#pragma once
// lookout.run and lookout.sweep: whole episodes, run with the GIL released.

#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "lookout/scenarios/scenario_loader.hpp"

namespace lookout::python {

void bindRun(pybind11::module_& m);

// set= of run, sweep and Env: a dict {dotted key: value}; a str value is YAML
// text as --set takes it, any other value is written as JSON (which YAML
// reads). `where` names the caller in the errors.
std::vector<scenarios::Override> overridesOf(const pybind11::object& set, const std::string& where);
// An unknown profile as an InputError naming the caller, before any work.
void checkProfile(const std::string& profile, const std::string& where);
// summary.json's text as a dict (json.loads: the numbers `lookout run --json` prints).
pybind11::object summaryDict(const std::string& json);

}  // namespace lookout::python
