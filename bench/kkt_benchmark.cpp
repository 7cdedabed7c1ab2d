// The backends side by side on the paper solve (alpha 0.5, d 1), N 100 to 400: ms per
// iteration split into the KKT solve, evaluations and the rest of IPOPT, and (ipopt-ldl and
// ipopt-stage, whose factorizations we count) factorizations per iteration; and stage-ipm, our
// own interior point method.
// Run: make bench BENCH_FILTER=Kkt
#include <benchmark/benchmark.h>

#include "linear_solver/ma27_api.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace {

void KktPaperSolve(benchmark::State& state, stsopt::Backend backend) {
  stsopt::Scenario scenario = stsopt::PaperScenario(stsopt::kSpatialPhases);
  scenario.alpha = 0.5;
  scenario.discretization.intervals = static_cast<int>(state.range(0));
  scenario.discretization.degree = 1;
  stsopt::SolveOptions options;
  options.backend = backend;
  stsopt::SolveSummary last;
  stsopt::linear_solver::Ma27Statistics ldl;
  for (auto _ : state) {
    stsopt::linear_solver::ResetMa27ThreadStatistics();
    const stsopt::Solution solution = stsopt::Solve(scenario, options);
    if (!solution.summary.converged()) {
      state.SkipWithError("solve did not converge");
      break;
    }
    last = solution.summary;
    ldl = stsopt::linear_solver::Ma27ThreadStatistics();
  }
  const double per_iteration = 1e3 / std::max(1, last.iterations);
  const double ipopt = last.solver_time + last.evaluation_time;
  state.counters["iterations"] = last.iterations;
  state.counters["ms_per_iter"] = ipopt * per_iteration;
  state.counters["kkt_ms_per_iter"] = last.kkt_time * per_iteration;
  state.counters["eval_ms_per_iter"] = last.evaluation_time * per_iteration;
  state.counters["rest_ms_per_iter"] =
      (last.solver_time - last.kkt_time) * per_iteration;
  if (backend == stsopt::Backend::kIpoptLdl || backend == stsopt::Backend::kIpoptStage) {
    state.counters["factor_per_iter"] = ldl.factorizations * per_iteration / 1e3;
    state.counters["factor_ms"] = 1e3 * ldl.factor_seconds / std::max(1, ldl.factorizations);
    state.counters["pivoting_share"] =
        static_cast<double>(ldl.pivoting_factorizations) / std::max(1, ldl.factorizations);
    state.counters["stage_share"] =
        static_cast<double>(ldl.stage_factorizations) / std::max(1, ldl.factorizations);
    state.counters["stage_replaced"] = ldl.stage_replacements;
    state.counters["singular_share"] =
        static_cast<double>(ldl.singular_reports) / std::max(1, ldl.factorizations);
    state.counters["solve_ms"] = 1e3 * ldl.solve_seconds / std::max(1, ldl.solves);
  }
  state.counters["objective"] = last.objective;
}

void BM_KktIpoptMumps(benchmark::State& state) {
  KktPaperSolve(state, stsopt::Backend::kIpoptMumps);
}
void BM_KktIpoptLdl(benchmark::State& state) { KktPaperSolve(state, stsopt::Backend::kIpoptLdl); }
void BM_KktIpoptStage(benchmark::State& state) {
  KktPaperSolve(state, stsopt::Backend::kIpoptStage);
}
// Our own interior point method (ip_algorithm/) on the same stage-ordered factorization; "rest"
// is then its own vector work, not IPOPT's.
void BM_KktStageIpm(benchmark::State& state) { KktPaperSolve(state, stsopt::Backend::kStageIpm); }
// MUMPS is not run at N 400: there its regularization climbs to 1e16 and the solve crawls
// through memory reallocations (more than 10 minutes, not converging); ipopt-ldl converges.
BENCHMARK(BM_KktIpoptMumps)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KktIpoptLdl)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KktIpoptStage)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KktStageIpm)->Arg(100)->Arg(200)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace
