// The Python module `stsopt` (pybind11): each file binds one part of the public API, and the
// module (module.cpp) calls them in turn. Errors are exceptions, never process exits: bad input
// raises ValueError naming the field, a solve that does not converge raises stsopt.SolveError.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "stsopt/scenario.h"

namespace stsopt::python {

namespace py = pybind11;

void BindScenario(py::module_& module);
void BindSolve(py::module_& module);
void BindPareto(py::module_& module);

// json.loads of `text`: the library's JSON writers give Python its dicts, so a dict from Python
// holds what the files hold, field for field.
py::object JsonToPython(const std::string& text);

// The discretization and clearance overrides that solve() and pareto() take, as keywords, on a
// copy of `scenario`; then the scenario's own validation (ValueError naming the field).
Scenario WithOverrides(const Scenario& scenario, const py::kwargs& overrides);

}  // namespace stsopt::python
