// Timings of the default 99-alpha sweep on the paper problem: on the paper's own single phase
// (N 100, d 1) with one worker, with one per core, and cold-started, for the warm-start saving;
// and on the default discretization (timed ends, N 30, d 2), which `make demo` runs. Run:
// make bench.
#include <unistd.h>

#include <benchmark/benchmark.h>

#include "stsopt/pareto.h"
#include "stsopt/scenario.h"

namespace {

void Sweep(benchmark::State& state, bool continuation,
           const char* phases = stsopt::kSpatialPhases) {
  stsopt::ParetoOptions options;  // 0.01:0.01:0.99
  options.jobs = static_cast<int>(state.range(0));
  options.continuation = continuation;
  options.verify = false;  // the sweep alone
  stsopt::ParetoFront front;
  for (auto _ : state) {
    front = stsopt::SweepParetoFront(stsopt::PaperScenario(phases), options);
    if (front.converged_count() != static_cast<int>(front.points.size())) {
      state.SkipWithError("some alpha did not converge");
      break;
    }
  }
  double iterations = 0;
  int cold = 0, retries = 0;
  for (const stsopt::ParetoPoint& p : front.points) {
    iterations += p.iterations + p.warm_iterations;
    cold += p.start != stsopt::StartKind::kWarm;
    retries += p.start == stsopt::StartKind::kColdAfterWarm;
  }
  state.counters["alphas"] = static_cast<double>(front.points.size());
  state.counters["mean_iterations"] = iterations / front.points.size();
  state.counters["cold_starts"] = cold;
  state.counters["cold_retries"] = retries;
  state.counters["workers"] = front.jobs;
}

void BM_ParetoFrontWarm(benchmark::State& state) { Sweep(state, true); }
void BM_ParetoFrontCold(benchmark::State& state) { Sweep(state, false); }
void BM_ParetoFrontTimedEndsWarm(benchmark::State& state) {
  Sweep(state, true, stsopt::kTimedEndsPhases);
}

const long kCores = sysconf(_SC_NPROCESSORS_ONLN) > 0 ? sysconf(_SC_NPROCESSORS_ONLN) : 1;

BENCHMARK(BM_ParetoFrontWarm)->Arg(1)->Arg(kCores)->ArgName("jobs")->Iterations(1)
    ->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_ParetoFrontTimedEndsWarm)->Arg(kCores)->ArgName("jobs")->Iterations(1)
    ->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_ParetoFrontCold)->Arg(kCores)->ArgName("jobs")->Iterations(1)
    ->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
