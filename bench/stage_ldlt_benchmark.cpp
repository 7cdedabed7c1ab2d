// One factorization and one solve of a random stage-structured KKT matrix of the paper's size
// (100 stages of 30-46 rows and 12 slacks, about 5000 rows, tests/stage_kkt_matrices.h): the
// stage-ordered block-tridiagonal LDL^T against our sparse ones on the same matrix (the
// analysis, done once per IPOPT analysis, is outside the timing).
// - StageLdlt: dense Bunch-Kaufman per stage (src/linear_solver/stage_ldlt.*);
// - BlockLdlt: 1x1 and 2x2 pivots fixed by PairedAmdOrdering, ipopt-ldl's fast path;
// - PivotingLdlt: AMD and threshold pivoting (u = 1e-6), ipopt-ldl's fall-back;
// - SparseLdlt: AMD and 1x1 pivots (the constraint diagonal -delta keeps it nonzero).
// And on the matrices IPOPT itself factors in the paper solve (N 100, d 1, alpha 0.5, ipopt-ldl,
// recorded once): StageLdlt in IPOPT's stage order (solver/kkt_stage_order.h) against our MA27
// functions (what ipopt-ldl runs: BlockLdlt, falling back to PivotingLdlt) over the same
// sequence of matrices, each factored and solved once.
// The StageLdlt runs are with and without the interiors condensed first (stage_interior.h), at
// N 100 and N 400 (each recorded once, on first use).
// Run: make bench BENCH_FILTER=StageLdlt (ratios from the medians of one run:
// --benchmark_repetitions=3 --benchmark_report_aggregates_only=true)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "linear_solver/amd_ordering.h"
#include "linear_solver/block_ldlt.h"
#include "linear_solver/pivoting_ldlt.h"
#include "linear_solver/sparse_ldlt.h"
#include "linear_solver/stage_ldlt.h"
#include "linear_solver/symmetric_matrix.h"
#include "ma27_recording.h"
#include "solver/kkt_stage_order.h"
#include "stage_kkt_matrices.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"

namespace {

using namespace stsopt;
using namespace stsopt::linear_solver;

constexpr double kZeroPivot = 1e-14;
constexpr double kGrowthLimit = 1e8;

// range(0): the constraint diagonal -delta as 10^-range(0) (0: delta = 0).
struct BenchMatrix {
  RandomStageKkt kkt;
  SymmetricMatrix matrix;
  std::vector<double> rhs;
};
BenchMatrix MakeBenchMatrix(int delta_exponent) {
  BenchMatrix m;
  StageKktShape shape;
  shape.stages = 100;
  shape.min_rows = 30;
  shape.max_rows = 46;
  shape.slacks = 12;  // as the paper's 1200 inequalities over 100 intervals
  shape.node = 10;
  shape.density = 0.2;
  shape.indefinite_hessian = true;
  shape.delta = delta_exponent == 0 ? 0.0 : std::pow(10.0, -delta_exponent);
  std::mt19937 random(2026);
  m.kkt = MakeStageKkt(shape, &random);
  int bad = 0;
  m.matrix.SetPattern(m.kkt.dimension, m.kkt.rows.size(), m.kkt.rows.data(), m.kkt.cols.data(),
                      &bad);
  m.matrix.SetValues(m.kkt.values.data());
  std::normal_distribution<double> normal;
  m.rhs.resize(m.kkt.dimension);
  for (double& v : m.rhs) v = normal(random);
  return m;
}

void Report(benchmark::State& state, const BenchMatrix& m, const FactorResult& result,
            const SolveReport& solve, long long entries) {
  state.counters["rows"] = m.kkt.dimension;
  state.counters["negative"] = result.negative_eigenvalues;
  state.counters["singular"] = result.singular;
  state.counters["unstable"] = result.unstable;
  state.counters["residual"] = solve.relative_residual;
  state.counters["refinements"] = solve.refinement_steps;
  state.counters["factor_entries"] = static_cast<double>(entries);
}

void BM_StageLdlt(benchmark::State& state) {
  const BenchMatrix m = MakeBenchMatrix(static_cast<int>(state.range(0)));
  StageLdlt ldlt;
  std::string error;
  if (!ldlt.Analyse(m.matrix, StagesInMatrixOrder(m.kkt.stage_begin), &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  StageFactorResult result;
  SolveReport solve;
  std::vector<double> x;
  StageFactorOptions options;
  options.condense_interior = state.range(1) != 0;
  for (auto _ : state) {
    result = ldlt.Factor(m.matrix, options);
    x = m.rhs;
    solve = ldlt.Solve(m.matrix, x.data());
  }
  Report(state, m, result.factor, solve, ldlt.factor_entries());
  state.counters["delayed_rows"] = result.delayed_rows;
  state.counters["growth_accepted"] = result.growth_accepted;
  state.counters["interior_pivots"] = result.interior_pivots;
  state.counters["dense_rows"] = result.dense_rows;
}

void BM_StageLdltBlockLdlt(benchmark::State& state) {
  const BenchMatrix m = MakeBenchMatrix(static_cast<int>(state.range(0)));
  BlockLdlt ldlt;
  ldlt.Analyse(m.matrix, PairedAmdOrdering(m.matrix, 1e-6));
  FactorResult result;
  SolveReport solve;
  std::vector<double> x;
  for (auto _ : state) {
    result = ldlt.Factor(m.matrix, kZeroPivot, kGrowthLimit);
    x = m.rhs;
    solve = ldlt.Solve(m.matrix, x.data());
  }
  Report(state, m, result, solve, ldlt.factor_nonzeros());
}

void BM_StageLdltPivotingLdlt(benchmark::State& state) {
  const BenchMatrix m = MakeBenchMatrix(static_cast<int>(state.range(0)));
  PivotingLdlt ldlt;
  ldlt.Analyse(m.matrix, AmdOrdering(m.matrix));
  FactorResult result;
  SolveReport solve;
  std::vector<double> x;
  for (auto _ : state) {
    result = ldlt.Factor(m.matrix, 1e-6, kZeroPivot);
    x = m.rhs;
    solve = ldlt.Solve(m.matrix, x.data());
  }
  Report(state, m, result, solve, ldlt.factor_nonzeros());
}

void BM_StageLdltSparseLdlt(benchmark::State& state) {
  const BenchMatrix m = MakeBenchMatrix(static_cast<int>(state.range(0)));
  SparseLdlt ldlt;
  ldlt.Analyse(m.matrix, AmdOrdering(m.matrix));
  FactorResult result;
  SolveReport solve;
  std::vector<double> x;
  for (auto _ : state) {
    result = ldlt.Factor(m.matrix, kZeroPivot);
    x = m.rhs;
    solve = ldlt.Solve(m.matrix, x.data());
  }
  Report(state, m, result, solve, ldlt.factor_nonzeros());
}

// IPOPT's main-system matrices of the paper solve, in the order it factored them.
struct IpoptMatrices {
  RecordedPattern pattern;
  std::vector<RecordedFactorization> factorizations;
  solver::KktStageOrder order;
  std::vector<double> rhs;
  bool valid = false;
};
const IpoptMatrices& PaperIpoptMatrices(int intervals) {
  static std::map<int, IpoptMatrices> recorded;
  const auto found = recorded.find(intervals);
  if (found != recorded.end()) return found->second;
  return recorded[intervals] = [intervals] {
    IpoptMatrices m;
    Scenario scenario = PaperScenario(kSpatialPhases);
    scenario.discretization.intervals = intervals;
    scenario.discretization.degree = 1;
    scenario.alpha = 0.5;
    const transcription::SolverFrame frame(scenario);
    const transcription::CollocationProblem problem(frame.scenario());
    const std::optional<solver::KktStageOrder> order = solver::IpoptKktStageOrder(problem);
    if (!order) return m;
    m.order = *order;
    SolveOptions options;
    options.backend = Backend::kIpoptLdl;
    {
      const RecordMa27Calls record;
      if (!Solve(scenario, options).summary.converged()) return m;
    }
    const Ma27Recording& recording = TheMa27Recording();
    for (size_t p = 0; p < recording.patterns.size(); ++p)
      if (recording.patterns[p].dimension == order->dimension()) {
        m.pattern = recording.patterns[p];
        for (const RecordedFactorization& f : recording.factorizations)
          if (f.pattern == static_cast<int>(p)) m.factorizations.push_back(f);
      }
    std::mt19937 random(5);
    std::normal_distribution<double> normal;
    m.rhs.resize(m.pattern.dimension);
    for (double& v : m.rhs) v = normal(random);
    m.valid = !m.factorizations.empty();
    return m;
  }();
}

// range(0): the intervals N; range(1): the sparse pivots' threshold u in percent (0: no sparse
// elimination, every stage factored densely); range(2): 1 to leave the rows coupled to the
// stage before to the dense factorization (StageFactorOptions::dense_interface), 0 not.
void BM_StageLdltIpoptMatrices(benchmark::State& state) {
  const IpoptMatrices& m = PaperIpoptMatrices(static_cast<int>(state.range(0)));
  StageFactorOptions options;
  options.condense_interior = state.range(1) != 0;
  options.interior_threshold = state.range(1) / 100.0;
  options.dense_interface = state.range(2) != 0;
  if (!m.valid) {
    state.SkipWithError("no recorded IPOPT matrices");
    return;
  }
  SymmetricMatrix matrix;
  int bad = 0;
  matrix.SetPattern(m.pattern.dimension, m.pattern.rows.size(), m.pattern.rows.data(),
                    m.pattern.cols.data(), &bad);
  StageLdlt ldlt;
  std::string error;
  if (!ldlt.Analyse(matrix, m.order.partition, &error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  int singular = 0, inertia_differs = 0, delayed = 0, growth_accepted = 0, leaves = 0;
  long long interior = 0, interior_left = 0, dense_rows = 0;
  int poor_residuals = 0;  // refined residual above 1e-12
  double worst_residual = 0;
  std::vector<double> x;
  for (auto _ : state) {
    singular = inertia_differs = delayed = growth_accepted = leaves = 0;
    interior = interior_left = dense_rows = 0;
    poor_residuals = 0;
    worst_residual = 0;
    for (const RecordedFactorization& f : m.factorizations) {
      matrix.SetValues(f.values.data());
      const StageFactorResult result = ldlt.Factor(matrix, options);
      delayed += result.delayed_rows;
      leaves += result.leaf_pivots;
      growth_accepted += result.growth_accepted;
      interior += result.interior_pivots;
      interior_left += result.interior_left;
      dense_rows += result.dense_rows;
      if (result.factor.singular) {
        ++singular;
        continue;
      }
      if (f.info1 == 0 && result.factor.negative_eigenvalues != f.negative) ++inertia_differs;
      x = m.rhs;
      const double residual = ldlt.Solve(matrix, x.data()).relative_residual;
      worst_residual = std::max(worst_residual, residual);
      poor_residuals += residual > 1e-12;
    }
  }
  const double count = static_cast<double>(m.factorizations.size());
  state.counters["matrices"] = count;
  state.counters["rows"] = m.pattern.dimension;
  state.counters["singular"] = singular;
  state.counters["singular_before"] = static_cast<double>(std::count_if(
      m.factorizations.begin(), m.factorizations.end(),
      [](const RecordedFactorization& f) { return f.info1 != 0; }));
  state.counters["inertia_differs"] = inertia_differs;
  state.counters["delayed_per_matrix"] = delayed / count;
  state.counters["leaves_per_matrix"] = leaves / count;
  state.counters["factor_entries"] = static_cast<double>(ldlt.factor_entries());  // the last
  state.counters["growth_accepted_per_matrix"] = growth_accepted / count;
  state.counters["worst_residual"] = worst_residual;
  state.counters["residuals_over_1e-12"] = poor_residuals;
  state.counters["interior_pivots_per_matrix"] = interior / count;
  state.counters["interior_left_per_matrix"] = interior_left / count;
  state.counters["dense_rows_per_matrix"] = dense_rows / count;
  state.counters["matrices_per_second"] =
      benchmark::Counter(count, benchmark::Counter::kIsIterationInvariantRate);
}

// Our MA27 functions as IPOPT calls them: one analysis, then each matrix factored and solved.
void BM_StageLdltIpoptMatricesMa27(benchmark::State& state) {
  const IpoptMatrices& m = PaperIpoptMatrices(static_cast<int>(state.range(0)));
  if (!m.valid) {
    state.SkipWithError("no recorded IPOPT matrices");
    return;
  }
  int n = m.pattern.dimension, nz = static_cast<int>(m.pattern.rows.size());
  int icntl[30], info[20], iw[2], liw = 2, iflag = 0, nsteps = 0;
  std::vector<int> ikeep(3 * static_cast<size_t>(n));
  int maxfrt = 0, la = nz;
  std::vector<int> scratch(2 * static_cast<size_t>(n) + 2);
  double cntl[5], ops = 0, w = 0;
  std::vector<double> a, x;
  int singular = 0;
  for (auto _ : state) {
    const Ma27InstanceScope instances;
    stsopt_ma27id(icntl, cntl);
    cntl[0] = 1e-8;  // IPOPT's ma27_pivtol
    stsopt_ma27ad(&n, &nz, m.pattern.rows.data(), m.pattern.cols.data(), iw, &liw, ikeep.data(),
                  scratch.data(), &nsteps, &iflag, icntl, cntl, info, &ops);
    singular = 0;
    for (const RecordedFactorization& f : m.factorizations) {
      a = f.values;
      stsopt_ma27bd(&n, &nz, m.pattern.rows.data(), m.pattern.cols.data(), a.data(), &la, iw,
                    &liw, ikeep.data(), &nsteps, &maxfrt, scratch.data(), icntl, cntl, info);
      if (info[0] != 0) {
        ++singular;
        continue;
      }
      x = m.rhs;
      stsopt_ma27cd(&n, a.data(), &la, iw, &liw, &w, &maxfrt, x.data(), scratch.data(), &nsteps,
                    icntl, cntl);
    }
  }
  const double count = static_cast<double>(m.factorizations.size());
  state.counters["matrices"] = count;
  state.counters["singular"] = singular;
  state.counters["matrices_per_second"] =
      benchmark::Counter(count, benchmark::Counter::kIsIterationInvariantRate);
}

// delta = 0 (IPOPT's first try, delta_c = 0) and 1e-8.
// range(1): 1 to condense the stages' interiors first.
BENCHMARK(BM_StageLdlt)
    ->Args({0, 1})
    ->Args({8, 1})
    ->Args({0, 0})
    ->Args({8, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StageLdltBlockLdlt)->Arg(0)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StageLdltPivotingLdlt)->Arg(0)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StageLdltSparseLdlt)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StageLdltIpoptMatrices)
    ->Args({100, 10, 1})
    ->Args({100, 10, 0})
    ->Args({100, 0, 1})
    ->Args({400, 10, 1})
    ->Args({400, 10, 0})
    ->Args({400, 0, 1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StageLdltIpoptMatricesMa27)->Arg(100)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace
