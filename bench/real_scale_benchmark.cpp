// Cold solves of the real-scale presets (issue 8's target: at most 300 IPOPT iterations each,
// from the built-in guess): iterations and the time split per alpha. Run:
//   make bench BENCH_FILTER=RealScale
#include <benchmark/benchmark.h>

#include <string>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace {

void RealScaleSolve(benchmark::State& state, const std::string& name, double alpha) {
  stsopt::Scenario scenario;
  std::string error;
  if (!stsopt::LoadScenario(name, &scenario, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  scenario.alpha = alpha;
  stsopt::SolveSummary last;
  for (auto _ : state) {
    const stsopt::Solution solution = stsopt::Solve(scenario, stsopt::SolveOptions{});
    last = solution.summary;
    if (!last.converged()) {
      state.SkipWithError(("did not converge: " + last.solver_status).c_str());
      break;
    }
  }
  state.counters["iterations"] = last.iterations;
  state.counters["evaluation_s"] = last.evaluation_time;
  state.counters["solver_s"] = last.solver_time;
  state.counters["objective"] = last.objective;
}

void RegisterRealScale() {
  for (const char* name : {"post-panamax-discharge", "megamax-load"})
    for (double alpha : {0.1, 0.5, 0.9, 0.99})
      benchmark::RegisterBenchmark(
          ("RealScale/" + std::string(name) + "/alpha:" + std::to_string(alpha).substr(0, 4)).c_str(),
          [name, alpha](benchmark::State& state) { RealScaleSolve(state, name, alpha); })
          ->Unit(benchmark::kSecond)
          ->Iterations(1);
}

const int registered = (RegisterRealScale(), 0);

}  // namespace
