// IPOPT's augmented system in stage order (src/solver/kkt_stage_order.*), on the matrices IPOPT
// 3.11 itself hands its linear solver: a paper solve with ipopt-ldl, every MA27 call recorded
// on its way to our MA27 functions. The layout [x free, s, y_c, y_d] is checked in the matrix
// (each slack row holds its diagonal and a -1 to its inequality's multiplier, nothing else);
// the stage partition must pass StageLdlt's check that every entry couples neighbours only,
// and StageLdlt's inertia must be the one our MA27 functions (BlockLdlt / PivotingLdlt)
// returned to IPOPT, and Eigen's dense one on a few.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>
#include <string>
#include <vector>

#include "linear_solver/stage_ldlt.h"
#include "ma27_recording.h"
#include "linear_solver/symmetric_matrix.h"
#include "solver/kkt_stage_order.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"

namespace stsopt {
namespace {

using linear_solver::RecordedFactorization;
using linear_solver::RecordedPattern;

TEST(KktStageOrder, IpoptsMatricesOfThePaperFactorStageByStageWithTheirInertia) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = 20;
  scenario.discretization.degree = 1;
  scenario.alpha = 0.5;
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  const std::optional<solver::KktStageOrder> order = solver::IpoptKktStageOrder(problem);
  ASSERT_TRUE(order.has_value());

  SolveOptions options;
  options.backend = Backend::kIpoptLdl;
  Solution solution;
  {
    const linear_solver::RecordMa27Calls record;
    solution = Solve(scenario, options);
  }
  const linear_solver::Ma27Recording& recording = linear_solver::TheMa27Recording();
  ASSERT_TRUE(solution.summary.converged()) << solution.summary.message;

  const int nx = order->free_variables, nd = order->inequalities, nc = order->equalities;
  int main_system = -1;
  for (size_t p = 0; p < recording.patterns.size(); ++p)
    if (recording.patterns[p].dimension == order->dimension()) main_system = p;
  ASSERT_GE(main_system, 0) << "no MA27 matrix of the dimension " << order->dimension();
  ASSERT_GT(nd, 0);

  // The slack rows [nx, nx + nd): the diagonal and -1 at (nx + nd + nc + i, nx + i) only.
  const RecordedPattern& pattern = recording.patterns[main_system];
  const RecordedFactorization* first = nullptr;
  for (const RecordedFactorization& f : recording.factorizations)
    if (f.pattern == main_system && first == nullptr) first = &f;
  ASSERT_NE(first, nullptr);
  std::vector<int> slack_entries(nd, 0);
  for (size_t t = 0; t < pattern.rows.size(); ++t) {
    const int i = pattern.rows[t] - 1, j = pattern.cols[t] - 1;
    for (int r : {i, j}) {
      if (r < nx || r >= nx + nd) continue;
      const int other = r == i ? j : i;
      if (other == r) continue;
      ++slack_entries[r - nx];
      EXPECT_EQ(other, nx + nd + nc + (r - nx)) << "slack row " << r;
      EXPECT_EQ(first->values[t], -1.0) << "slack row " << r;
    }
  }
  for (int i = 0; i < nd; ++i) EXPECT_EQ(slack_entries[i], 1) << "slack " << i;

  linear_solver::SymmetricMatrix matrix;
  int bad = 0;
  ASSERT_TRUE(matrix.SetPattern(pattern.dimension, pattern.rows.size(), pattern.rows.data(),
                                pattern.cols.data(), &bad));
  linear_solver::StageLdlt ldlt;
  std::string error;
  ASSERT_TRUE(ldlt.Analyse(matrix, order->partition, &error)) << error;

  int compared = 0, dense_checked = 0;
  std::mt19937 random(3);
  std::normal_distribution<double> normal;
  for (size_t k = 0; k < recording.factorizations.size(); ++k) {
    const RecordedFactorization& f = recording.factorizations[k];
    if (f.pattern != main_system || f.info1 != 0) continue;
    matrix.SetValues(f.values.data());
    // Every stage factored densely first, then condensed to its border (the default, kept).
    linear_solver::StageFactorOptions dense_stages;
    dense_stages.condense_interior = false;
    const linear_solver::StageFactorResult dense = ldlt.Factor(matrix, dense_stages);
    const linear_solver::StageFactorResult result = ldlt.Factor(matrix, {});
    ASSERT_FALSE(result.factor.singular) << "factorization " << k;
    ASSERT_FALSE(dense.factor.singular) << "factorization " << k;
    EXPECT_EQ(dense.factor.negative_eigenvalues, f.negative) << "factorization " << k;
    // The sparse pivots did most of the work: fewer than half of the rows went dense.
    EXPECT_GT(result.interior_pivots, 0) << "factorization " << k;
    EXPECT_LT(2 * result.dense_rows, pattern.dimension) << "factorization " << k;
    EXPECT_EQ(result.factor.negative_eigenvalues, f.negative) << "factorization " << k;
    EXPECT_EQ(result.factor.positive_eigenvalues + result.factor.negative_eigenvalues,
              pattern.dimension);
    std::vector<double> b(pattern.dimension), x;
    for (double& v : b) v = normal(random);
    x = b;
    EXPECT_LT(ldlt.Solve(matrix, x.data()).relative_residual, 1e-13) << "factorization " << k;
    ++compared;
    if (k % 25 == 0) {
      Eigen::MatrixXd a = Eigen::MatrixXd::Zero(pattern.dimension, pattern.dimension);
      for (size_t t = 0; t < f.values.size(); ++t) {
        const int i = pattern.rows[t] - 1, j = pattern.cols[t] - 1;
        a(i, j) += f.values[t];
        if (i != j) a(j, i) += f.values[t];
      }
      const Eigen::VectorXd lambda =
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a, Eigen::EigenvaluesOnly).eigenvalues();
      EXPECT_EQ(result.factor.negative_eigenvalues, (lambda.array() < 0).count())
          << "factorization " << k;
      ++dense_checked;
    }
  }
  EXPECT_GT(compared, 20);
  EXPECT_GT(dense_checked, 0);
}

}  // namespace
}  // namespace stsopt
