#pragma once
// The C++ half of lookout.Env (lookout/env.py): one episode stepped from
// Python, each step's command given by the caller. The GIL is released while
// the simulation runs between two control steps.

#include <pybind11/pybind11.h>

namespace lookout::python {

void bindEnv(pybind11::module_& m);

}  // namespace lookout::python
