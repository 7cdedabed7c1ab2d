// Cold solves of the real-scale presets and of the real-scale issue's own case (issue 8's
// target: at most 300 IPOPT iterations each, from the built-in guess): iterations and the time
// split per alpha. The issue's case (tests/data/real40t.json: 30 t trolley, 40 t payload, 45 m
// rail, 50 m travel) runs with its objective scales (60 s, 1 kWh) and, as a new user would
// first write it, without them (time in s against energy in J: tests/data/real40t-unit.json,
// solved with the automatic resolution bound of transcription/resolution_bound.h), and so do
// four variants of it without the block (tests/data/real60t-unit.json: 60 t, 60 m travel,
// rail 50; real20t-load-unit.json: 20 t, loading 50 m -> 0; real10t-75m-unit.json: 10 t, 75 m;
// real80t-rail55-unit.json: 80 t under a 40 t trolley, rail 55). Each entry
// also reports the move's time and whether the drive replay verifies it. Run:
//   make bench BENCH_FILTER=RealScale
#include <benchmark/benchmark.h>

#include <string>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace {

constexpr const char* kIssueCase = STSOPT_SOURCE_DIR "/tests/data/real40t.json";
constexpr const char* kData = STSOPT_SOURCE_DIR "/tests/data/";

void RealScaleSolve(benchmark::State& state, const std::string& name, double alpha,
                    bool unit_objective_scales) {
  stsopt::Scenario scenario;
  std::string error;
  if (!stsopt::LoadScenario(name, &scenario, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  scenario.alpha = alpha;
  if (unit_objective_scales) scenario.objective = stsopt::ObjectiveScales{};
  stsopt::SolveSummary last;
  double final_time = 0.0;
  bool verified = false;
  for (auto _ : state) {
    const stsopt::Solution solution = stsopt::Solve(scenario, stsopt::SolveOptions{});
    last = solution.summary;
    final_time = solution.final_time;
    state.PauseTiming();
    verified = last.converged() && stsopt::Verify(solution).verified();
    state.ResumeTiming();
    if (!last.converged()) {
      state.SkipWithError(("did not converge: " + last.solver_status).c_str());
      break;
    }
  }
  state.counters["iterations"] = last.iterations;
  state.counters["evaluation_s"] = last.evaluation_time;
  state.counters["solver_s"] = last.solver_time;
  state.counters["objective"] = last.objective;
  state.counters["final_time_s"] = final_time;
  state.counters["verified"] = verified ? 1 : 0;
}

void RegisterRealScale() {
  struct Case {
    std::string label, scenario;
    bool unit_objective_scales;
  };
  const Case cases[] = {{"post-panamax-discharge", "post-panamax-discharge", false},
                        {"megamax-load", "megamax-load", false},
                        {"issue-40t", kIssueCase, false},
                        {"issue-40t-unit-scales", kIssueCase, true},
                        {"real60t-unit", kData + std::string("real60t-unit.json"), false},
                        {"real20t-load-unit", kData + std::string("real20t-load-unit.json"), false},
                        {"real10t-75m-unit", kData + std::string("real10t-75m-unit.json"), false},
                        {"real80t-rail55-unit", kData + std::string("real80t-rail55-unit.json"),
                         false}};
  for (const Case& c : cases)
    for (double alpha : {0.1, 0.5, 0.9, 0.99})
      benchmark::RegisterBenchmark(
          ("RealScale/" + c.label + "/alpha:" + std::to_string(alpha).substr(0, 4)).c_str(),
          [c, alpha](benchmark::State& state) {
            RealScaleSolve(state, c.scenario, alpha, c.unit_objective_scales);
          })
          ->Unit(benchmark::kSecond)
          ->Iterations(1);
}

const int registered = (RegisterRealScale(), 0);

}  // namespace
