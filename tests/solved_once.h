// One solve per named case, shared by the tests of one executable.
#pragma once

#include <map>
#include <string>

#include "stsopt/solve.h"

namespace stsopt {

inline const Solution& Solved(const std::string& name, const Scenario& scenario) {
  static std::map<std::string, Solution> solved;
  auto found = solved.find(name);
  if (found == solved.end()) found = solved.emplace(name, Solve(scenario, SolveOptions{})).first;
  return found->second;
}

}  // namespace stsopt
