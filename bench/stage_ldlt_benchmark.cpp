// One factorization and one solve of a random stage-structured KKT matrix of the paper's size
// (100 stages of 40-60 rows, about 5000 rows, tests/stage_kkt_matrices.h): the stage-ordered
// block-tridiagonal LDL^T against our sparse ones on the same matrix (the analysis, done once
// per IPOPT analysis, is outside the timing).
// - StageLdlt: dense Bunch-Kaufman per stage (src/linear_solver/stage_ldlt.*);
// - BlockLdlt: 1x1 and 2x2 pivots fixed by PairedAmdOrdering, ipopt-ldl's fast path;
// - PivotingLdlt: AMD and threshold pivoting (u = 1e-6), ipopt-ldl's fall-back;
// - SparseLdlt: AMD and 1x1 pivots (the constraint diagonal -delta keeps it nonzero).
// Run: make bench BENCH_FILTER=StageLdlt (ratios from the medians of one run:
// --benchmark_repetitions=3 --benchmark_report_aggregates_only=true)
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "linear_solver/amd_ordering.h"
#include "linear_solver/block_ldlt.h"
#include "linear_solver/pivoting_ldlt.h"
#include "linear_solver/sparse_ldlt.h"
#include "linear_solver/stage_ldlt.h"
#include "linear_solver/symmetric_matrix.h"
#include "stage_kkt_matrices.h"

namespace {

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
  shape.min_rows = 40;
  shape.max_rows = 60;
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
  for (auto _ : state) {
    result = ldlt.Factor(m.matrix, {});
    x = m.rhs;
    solve = ldlt.Solve(m.matrix, x.data());
  }
  Report(state, m, result.factor, solve, ldlt.factor_entries());
  state.counters["delayed_rows"] = result.delayed_rows;
  state.counters["growth_accepted"] = result.growth_accepted;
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

// delta = 0 (IPOPT's first try, delta_c = 0) and 1e-8.
BENCHMARK(BM_StageLdlt)->Arg(0)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StageLdltBlockLdlt)->Arg(0)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StageLdltPivotingLdlt)->Arg(0)->Arg(8)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StageLdltSparseLdlt)->Arg(8)->Unit(benchmark::kMillisecond);

}  // namespace
