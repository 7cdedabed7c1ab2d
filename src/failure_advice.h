// What a solve that did not converge most likely ran into, and what to try, from the scenario
// and the status alone (issue 11: every failure names a likely cause and a suggestion).
#pragma once

#include <string>

#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt {

// "likely cause: ...; try ..." sentences, joined by "; ", for any status but kConverged and
// kInvalidInput (empty for those). `warm` when the solve started from a neighbour's solution.
std::string FailureAdvice(const Scenario& scenario, SolveStatus status, bool warm);

}  // namespace stsopt
