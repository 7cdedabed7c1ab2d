// Solves the paper's single phase at N 20 through the installed library and prints the
// objective with every digit, for tests/install_test.sh to compare with the installed CLI's.
#include <cstdio>

#include "stsopt/scenario.h"
#include "stsopt/solve.h"

int main() {
  stsopt::Scenario scenario = stsopt::PaperScenario(stsopt::kSpatialPhases);
  scenario.discretization.intervals = 20;
  const stsopt::Solution solution = stsopt::Solve(scenario, stsopt::SolveOptions{});
  if (!solution.summary.converged()) {
    std::fprintf(stderr, "consumer: %s\n", solution.summary.message.c_str());
    return 1;
  }
  std::printf("%.17g\n", solution.summary.objective);
  return 0;
}
