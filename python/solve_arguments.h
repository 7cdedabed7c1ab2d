// The solver keywords solve() and pareto() share, checked as SolveOptions::IsValid checks them.
#pragma once

#include <map>
#include <string>

#include "bindings.h"
#include "stsopt/solve.h"

namespace stsopt::python {

SolveOptions SolveOptionsFrom(const std::string& backend, double time_limit,
                              const std::map<std::string, py::object>& ipopt_options);

}  // namespace stsopt::python
