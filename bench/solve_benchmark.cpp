// Timings of the paper solve. Run: make bench (or build/bench/stsopt_bench).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace {

void ScenarioSolve(benchmark::State& state, const stsopt::Scenario& scenario) {
  stsopt::SolveSummary last;
  for (auto _ : state) {
    const stsopt::Solution solution = stsopt::Solve(scenario, stsopt::SolveOptions{});
    if (!solution.summary.converged()) {
      state.SkipWithError("solve did not converge");
      break;
    }
    last = solution.summary;
  }
  state.counters["iterations"] = last.iterations;
  state.counters["evaluation_s"] = last.evaluation_time;
  state.counters["solver_s"] = last.solver_time;
  state.counters["objective"] = last.objective;
}

void PaperSolve(benchmark::State& state, int intervals, int degree, double alpha,
                const char* phases = stsopt::kSpatialPhases, int time_intervals = 12) {
  stsopt::Scenario scenario = stsopt::PaperScenario(phases);
  scenario.alpha = alpha;
  scenario.discretization.intervals = intervals;
  scenario.discretization.degree = degree;
  scenario.discretization.time_intervals = time_intervals;
  ScenarioSolve(state, scenario);
}

void BM_PaperN100D1Alpha05(benchmark::State& state) { PaperSolve(state, 100, 1, 0.5); }
BENCHMARK(BM_PaperN100D1Alpha05)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_PaperN100D1Alpha099(benchmark::State& state) { PaperSolve(state, 100, 1, 0.99); }
BENCHMARK(BM_PaperN100D1Alpha099)->Unit(benchmark::kMillisecond);

void BM_PaperN100D1Alpha001(benchmark::State& state) { PaperSolve(state, 100, 1, 0.01); }
BENCHMARK(BM_PaperN100D1Alpha001)->Unit(benchmark::kMillisecond);

// Issue 9: the three-phase problem against the single spatial phase above (same N and d).
void BM_PaperTimedEndsAlpha05(benchmark::State& state) {
  PaperSolve(state, 100, 1, 0.5, stsopt::kTimedEndsPhases);
}
BENCHMARK(BM_PaperTimedEndsAlpha05)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_PaperTimedEndsAlpha099(benchmark::State& state) {
  PaperSolve(state, 100, 1, 0.99, stsopt::kTimedEndsPhases);
}
BENCHMARK(BM_PaperTimedEndsAlpha099)->Unit(benchmark::kMillisecond);

void BM_PaperTimedEndsAlpha001(benchmark::State& state) {
  PaperSolve(state, 100, 1, 0.01, stsopt::kTimedEndsPhases);
}
BENCHMARK(BM_PaperTimedEndsAlpha001)->Unit(benchmark::kMillisecond);

// The three-phase setting that verifies on paper (README, Timed ends): N 30, d 2, 8 time
// intervals, against the single phase's N 100, d 1 above.
void BM_PaperTimedEndsN30D2Alpha05(benchmark::State& state) {
  PaperSolve(state, 30, 2, 0.5, stsopt::kTimedEndsPhases, 8);
}
BENCHMARK(BM_PaperTimedEndsN30D2Alpha05)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_PaperTimedEndsN30D2Alpha099(benchmark::State& state) {
  PaperSolve(state, 30, 2, 0.99, stsopt::kTimedEndsPhases, 8);
}
BENCHMARK(BM_PaperTimedEndsN30D2Alpha099)->Unit(benchmark::kMillisecond);

void BM_PaperTimedEndsN30D2Alpha001(benchmark::State& state) {
  PaperSolve(state, 30, 2, 0.01, stsopt::kTimedEndsPhases, 8);
}
BENCHMARK(BM_PaperTimedEndsN30D2Alpha001)->Unit(benchmark::kMillisecond);

// Issue 9, vertical lifts: post-panamax-discharge as built in (timed ends N 30, d 2, 8; a 0.6 m
// lift off the deck stack, a 3.2 m lowering onto the chassis), its 10 m hold lift through cell
// guides (tests/test_vertical_lifts.cpp), and the same move as one spatial phase (the paper's
// N 100, d 1; it cannot lift, so without them). Wall time, since the set-up and the replays'
// threads are part of what a user waits for.
stsopt::Scenario PostPanamax() {
  stsopt::Scenario scenario;
  std::string error;
  if (!stsopt::LoadScenario("post-panamax-discharge", &scenario, &error)) std::abort();
  return scenario;
}

void BM_PostPanamaxSinglePhaseN100D1(benchmark::State& state) {
  stsopt::Scenario scenario = PostPanamax();
  scenario.discretization = stsopt::DefaultDiscretization(stsopt::kSpatialPhases);  // N 100, d 1
  scenario.start.vertical_travel = scenario.end.vertical_travel = 0.0;
  ScenarioSolve(state, scenario);
}
BENCHMARK(BM_PostPanamaxSinglePhaseN100D1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PostPanamaxLifts(benchmark::State& state) { ScenarioSolve(state, PostPanamax()); }
BENCHMARK(BM_PostPanamaxLifts)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PostPanamaxHoldLift10m(benchmark::State& state) {
  stsopt::Scenario scenario = PostPanamax();
  stsopt::Stack& cell = scenario.stacks.back();  // [26.781, 28], under the start
  cell.height += scenario.limits.clearance - 10.0;
  scenario.start.depth = scenario.rail_height - cell.height;
  scenario.start.vertical_travel = 10.0;
  ScenarioSolve(state, scenario);
}
BENCHMARK(BM_PostPanamaxHoldLift10m)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
