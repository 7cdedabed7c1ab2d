// The stage-ordered block-tridiagonal LDL^T (src/linear_solver/stage_ldlt.*): the inertia on
// matrices whose eigenvalues are known in closed form and against Eigen's dense eigenvalues,
// solutions against a dense LU and the residual the solve claims against one computed here,
// singular matrices reported singular, and stages whose block is singular alone merged.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "kkt_test_matrices.h"
#include "linear_solver/stage_ldlt.h"
#include "linear_solver/symmetric_matrix.h"
#include "stage_kkt_matrices.h"

namespace stsopt::linear_solver {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Inertia {
  int positive = 0, negative = 0, zero = 0;
};
// Eigen's dense eigenvalues; |lambda| <= 1e-10 |A| counts as zero.
Inertia DenseInertia(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd lambda = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  const double zero = 1e-10 * lambda.cwiseAbs().maxCoeff();
  Inertia inertia;
  for (double l : lambda) {
    if (std::abs(l) <= zero)
      ++inertia.zero;
    else if (l > 0)
      ++inertia.positive;
    else
      ++inertia.negative;
  }
  return inertia;
}

Eigen::MatrixXd Dense(int n, const std::vector<int>& rows, const std::vector<int>& cols,
                      const std::vector<double>& values) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (size_t t = 0; t < values.size(); ++t) {
    const int i = rows[t] - 1, j = cols[t] - 1;
    a(i, j) += values[t];
    if (i != j) a(j, i) += values[t];
  }
  return a;
}

struct Factored {
  SymmetricMatrix matrix;
  StageLdlt ldlt;
  StageFactorResult result;
};
void FactorTriplets(int n, const std::vector<int>& rows, const std::vector<int>& cols,
                    const std::vector<double>& values, StagePartition partition, Factored* f,
                    const StageFactorOptions& options = {}) {
  int bad = 0;
  ASSERT_TRUE(f->matrix.SetPattern(n, rows.size(), rows.data(), cols.data(), &bad));
  f->matrix.SetValues(values.data());
  std::string error;
  ASSERT_TRUE(f->ldlt.Analyse(f->matrix, std::move(partition), &error)) << error;
  f->result = f->ldlt.Factor(f->matrix, options);
}
void FactorDense(const Eigen::MatrixXd& a, std::vector<int> stage_begin, Factored* f) {
  const Triplets t = LowerTriplets(a);
  FactorTriplets(a.rows(), t.rows, t.cols, t.values, StagesInMatrixOrder(std::move(stage_begin)),
                 f);
}
void FactorKkt(const RandomStageKkt& kkt, Factored* f, const StageFactorOptions& options = {}) {
  FactorTriplets(kkt.dimension, kkt.rows, kkt.cols, kkt.values,
                 StagesInMatrixOrder(kkt.stage_begin), f, options);
}

std::vector<int> EvenStages(int n, int size) {
  std::vector<int> begin;
  for (int p = 0; p < n; p += size) begin.push_back(p);
  begin.push_back(n);
  return begin;
}

void ExpectInertia(const Factored& f, const Inertia& expected) {
  ASSERT_FALSE(f.result.factor.singular);
  EXPECT_EQ(expected.zero, 0);
  EXPECT_EQ(f.result.factor.positive_eigenvalues, expected.positive);
  EXPECT_EQ(f.result.factor.negative_eigenvalues, expected.negative);
}

// The solve against a dense LU (forward error) and its claimed residual against |b - A x|
// computed here.
struct SolveCheck {
  double forward_error = 0, backward_error = 0, claimed_residual = 0;
};
SolveCheck CheckSolve(const Factored& f, const Eigen::MatrixXd& a, std::mt19937* random) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd b(a.rows());
  for (int i = 0; i < a.rows(); ++i) b[i] = normal(*random);
  const Eigen::VectorXd x_dense = Eigen::FullPivLU<Eigen::MatrixXd>(a).solve(b);
  Eigen::VectorXd x = b;
  const SolveReport report = f.ldlt.Solve(f.matrix, x.data());
  SolveCheck check;
  check.forward_error = (x - x_dense).lpNorm<Eigen::Infinity>() / x_dense.lpNorm<Eigen::Infinity>();
  // The same norms as RefinedSolve: the infinity norm of A bounded by its largest entry.
  check.backward_error = (a * x - b).lpNorm<Eigen::Infinity>() /
                         (a.cwiseAbs().maxCoeff() * x.lpNorm<Eigen::Infinity>() +
                          b.lpNorm<Eigen::Infinity>());
  check.claimed_residual = report.relative_residual;
  return check;
}

// The residual the solve reports is the one computed here (to a factor 2 of rounding, or both
// at the level of double precision).
void ExpectClaimedResidual(const SolveCheck& check) {
  EXPECT_LE(check.backward_error, std::max(2 * check.claimed_residual, 1e-16));
  EXPECT_LE(check.claimed_residual, std::max(2 * check.backward_error, 1e-16));
}

// Tridiagonal Toeplitz: eigenvalues a + 2 b cos(k pi / (n + 1)), k = 1..n.
Eigen::MatrixXd Toeplitz(int n, double a, double b) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    t(i, i) = a;
    if (i + 1 < n) t(i, i + 1) = t(i + 1, i) = b;
  }
  return t;
}
Inertia ToeplitzInertia(int n, double a, double b) {
  Inertia inertia;
  for (int k = 1; k <= n; ++k) {
    const double lambda = a + 2 * b * std::cos(k * kPi / (n + 1));
    (lambda > 0 ? inertia.positive : inertia.negative)++;
  }
  return inertia;
}

TEST(StageLdlt, TridiagonalToeplitzHasItsClosedFormInertiaForEveryStageSize) {
  const int n = 24;
  for (double a : {0.5, -0.7, 1.3}) {
    for (int size : {1, 2, 3, 5, 24}) {
      Factored f;
      FactorDense(Toeplitz(n, a, 1.0), EvenStages(n, size), &f);
      SCOPED_TRACE("a " + std::to_string(a) + ", stages of " + std::to_string(size));
      ExpectInertia(f, ToeplitzInertia(n, a, 1.0));
      std::mt19937 random(size);
      const SolveCheck check = CheckSolve(f, Toeplitz(n, a, 1.0), &random);
      EXPECT_LT(check.forward_error, 1e-12);
      EXPECT_LT(check.backward_error, 1e-15);
    }
  }
}

// With a zero diagonal, every 1x1 stage is a zero pivot alone, [0 1; 1 0] with its neighbour
// is not: every other row is delayed into the next stage. For odd n, cos(k pi / (n + 1)) = 0
// at k = (n + 1) / 2: the matrix is singular and must be reported so.
TEST(StageLdlt, ZeroDiagonalRowsAreDelayedAndAnExactlySingularMatrixIsReported) {
  Factored even;
  FactorDense(Toeplitz(12, 0.0, 1.0), EvenStages(12, 1), &even);
  ExpectInertia(even, ToeplitzInertia(12, 0.0, 1.0));
  EXPECT_EQ(even.result.delayed_rows, 6);

  Factored odd;
  FactorDense(Toeplitz(11, 0.0, 1.0), EvenStages(11, 1), &odd);
  EXPECT_TRUE(odd.result.factor.singular);
  EXPECT_EQ(odd.result.zero_eigenvalues, 1);
  EXPECT_EQ(odd.result.factor.rank, 10);
  Eigen::VectorXd b = Eigen::VectorXd::Ones(11), x = b;
  EXPECT_EQ(odd.ldlt.Solve(odd.matrix, x.data()).relative_residual, 1.0);
  EXPECT_EQ(x, b);
}

// [h I, J^T; J, 0] with J (m x n) of full row rank has n positive and m negative eigenvalues
// (h / 2 +- sqrt(h^2 / 4 + sigma_i^2) for J's singular values, h on J's null space). J is a
// chain of differences x_k+1 - x_k - u_k, in stages (x_k, u_k, row k).
TEST(StageLdlt, EqualityConstrainedKktHasOnePositivePerVariableAndOneNegativePerRow) {
  const int stages = 6, nx = 2;
  const int per_stage = 3 * nx, n = stages * per_stage + nx;  // x_k, u_k, rows; final x_N
  for (double h : {1.0, 1e-3, 50.0}) {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
    for (int s = 0; s < stages; ++s) {
      const int x = s * per_stage, u = x + nx, c = u + nx, next = x + per_stage;
      for (int i = 0; i < nx; ++i) {
        k(x + i, x + i) = k(u + i, u + i) = h;
        k(c + i, next + i) = k(next + i, c + i) = 1.0;
        k(c + i, x + i) = k(x + i, c + i) = -1.0;
        k(c + i, u + i) = k(u + i, c + i) = -0.5 * (i + 1);
      }
    }
    for (int i = 0; i < nx; ++i) k(n - nx + i, n - nx + i) = h;
    std::vector<int> begin = EvenStages(stages * per_stage, per_stage);
    begin.back() = n;  // the final node joins the last stage
    Factored f;
    FactorDense(k, begin, &f);
    const int variables = stages * 2 * nx + nx, rows = stages * nx;
    ExpectInertia(f, {variables, rows, 0});
    ExpectInertia(f, DenseInertia(k));
  }
}

struct RandomCase {
  std::string name;
  StageKktShape shape;
};
std::vector<RandomCase> NonsingularCases() {
  std::vector<RandomCase> cases;
  StageKktShape base;
  base.stages = 12;
  cases.push_back({"zero constraint diagonal", base});
  base.delta = 1e-8;
  cases.push_back({"delta 1e-8", base});
  base.indefinite_hessian = true;
  cases.push_back({"indefinite Hessian", base});
  base.row_scale = 3.0;
  cases.push_back({"rows over 6 decades", base});
  base.delta = 0.0;
  base.density = 0.15;
  cases.push_back({"sparse blocks, rows over 6 decades", base});
  return cases;
}

TEST(StageLdlt, RandomStageKktHasTheDenseInertiaAndTheDenseSolution) {
  for (const RandomCase& c : NonsingularCases()) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE(c.name + ", seed " + std::to_string(seed));
      std::mt19937 random(seed);
      const RandomStageKkt kkt = MakeStageKkt(c.shape, &random);
      Factored f;
      FactorKkt(kkt, &f);
      // The inertia of the unscaled matrix (a congruence keeps it), where Eigen's is accurate.
      const Eigen::MatrixXd unscaled = Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.unscaled);
      ExpectInertia(f, DenseInertia(unscaled));
      const Eigen::MatrixXd a = Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.values);
      const SolveCheck check = CheckSolve(f, a, &random);
      EXPECT_LT(check.backward_error, 1e-14);
      ExpectClaimedResidual(check);
      if (c.shape.row_scale == 0.0) EXPECT_LT(check.forward_error, 1e-9);
    }
  }
}

// The default condenses each stage to its border with sparse threshold pivots first; every
// stage factored densely (condense_interior off) must give the same inertia and solution, with
// fewer rows in the dense blocks. A stricter threshold (u 0.5) moves more rows to the dense
// blocks, not the result.
TEST(StageLdlt, CondensedStagesGiveTheDenseStagesInertiaAndSolution) {
  for (const RandomCase& c : NonsingularCases()) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(c.name + ", seed " + std::to_string(seed));
      std::mt19937 random(seed);
      const RandomStageKkt kkt = MakeStageKkt(c.shape, &random);
      const Eigen::MatrixXd a = Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.values);
      const Inertia expected =
          DenseInertia(Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.unscaled));
      StageFactorOptions dense_stages, strict;
      dense_stages.condense_interior = false;
      strict.interior_threshold = 0.5;
      Factored dense, condensed, stricter;
      FactorKkt(kkt, &dense, dense_stages);
      FactorKkt(kkt, &condensed);
      FactorKkt(kkt, &stricter, strict);
      for (const Factored* f : {&dense, &condensed, &stricter}) {
        ExpectInertia(*f, expected);
        const SolveCheck check = CheckSolve(*f, a, &random);
        EXPECT_LT(check.backward_error, 1e-14);
        ExpectClaimedResidual(check);
      }
      EXPECT_EQ(dense.result.interior_pivots, 0);
      EXPECT_EQ(dense.result.dense_rows + dense.result.leaf_pivots, kkt.dimension);
      EXPECT_GT(condensed.result.interior_pivots, 0);
      EXPECT_LT(condensed.result.dense_rows, dense.result.dense_rows);
      EXPECT_LE(condensed.result.dense_rows, stricter.result.dense_rows);
    }
  }
}

// A stage block whose rows all fail the sparse test (u = 1 lets no pivot pass, as every
// column has an entry at least as large as its diagonal or a 2x2 block that grows) falls back
// to Bunch-Kaufman on the whole block, with the same inertia.
TEST(StageLdlt, SparsePivotsThatFailTheTestAreLeftToTheDenseFactorization) {
  StageKktShape shape;
  shape.stages = 8;
  shape.indefinite_hessian = true;
  std::mt19937 random(11);
  const RandomStageKkt kkt = MakeStageKkt(shape, &random);
  StageFactorOptions none_pass;
  none_pass.interior_threshold = 1.0;
  Factored f;
  FactorKkt(kkt, &f, none_pass);
  ExpectInertia(f, DenseInertia(Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.unscaled)));
  EXPECT_GT(f.result.interior_left, 0);
  const SolveCheck check =
      CheckSolve(f, Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.values), &random);
  EXPECT_LT(check.backward_error, 1e-14);
}

// A constraint row on the next node alone: with delta = 0 its stage's block has a zero row
// and column, so the row is delayed into the next stage; the matrix is not singular.
TEST(StageLdlt, AStageSingularAloneDelaysItsRowAndKeepsTheExactInertia) {
  StageKktShape shape;
  shape.stages = 10;
  shape.next_node_rows = true;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    std::mt19937 random(seed);
    const RandomStageKkt kkt = MakeStageKkt(shape, &random);
    const Eigen::MatrixXd a = Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.values);
    Factored f;
    FactorKkt(kkt, &f);
    ExpectInertia(f, DenseInertia(a));
    EXPECT_EQ(f.result.delayed_rows, shape.stages - 1);
    const SolveCheck check = CheckSolve(f, a, &random);
    EXPECT_LT(check.backward_error, 1e-14);
    EXPECT_LT(check.forward_error, 1e-9);
    // Without delays, the first stage's zero pivot makes the matrix look singular.
    StageFactorOptions no_delays;
    no_delays.max_delays = 0;
    Factored undelayed;
    FactorKkt(kkt, &undelayed, no_delays);
    EXPECT_TRUE(undelayed.result.factor.singular);
  }
}

// Repeated constraint rows: with delta = 0 the matrix is singular (two equal rows) and must be
// reported singular; with delta = 1e-8 it is not (an eigenvalue -delta per repeated row), and
// the solve must reach the residual it claims.
TEST(StageLdlt, RankDeficientConstraintBlocksAreSingularOrSolvedToTheClaimedResidual) {
  StageKktShape shape;
  shape.stages = 8;
  shape.duplicate_rows = 2;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 random(seed);
    shape.delta = 0.0;
    const RandomStageKkt singular = MakeStageKkt(shape, &random);
    ASSERT_GT(DenseInertia(Dense(singular.dimension, singular.rows, singular.cols,
                                 singular.values)).zero, 0);
    Factored f;
    FactorKkt(singular, &f);
    EXPECT_TRUE(f.result.factor.singular);

    for (double row_scale : {0.0, 2.0}) {
      shape.delta = 1e-8;
      shape.row_scale = row_scale;
      const RandomStageKkt regular = MakeStageKkt(shape, &random);
      const Eigen::MatrixXd a = Dense(regular.dimension, regular.rows, regular.cols,
                                      regular.values);
      Factored g;
      FactorKkt(regular, &g);
      ExpectInertia(g, DenseInertia(Dense(regular.dimension, regular.rows, regular.cols,
                                          regular.unscaled)));
      const SolveCheck check = CheckSolve(g, a, &random);
      ExpectClaimedResidual(check);
      EXPECT_LT(check.claimed_residual, 1e-12);
    }
    shape.row_scale = 0.0;
  }
}

// Badly conditioned: delta = 1e-12 on a row on the next node alone makes S_k nearly singular
// (a pivot -1e-12, not zero); its coupling update grows past the limit, so the weak row is
// delayed, and the inertia stays exact.
TEST(StageLdlt, GrowthPastTheLimitDelaysTheWeakRow) {
  StageKktShape shape;
  shape.stages = 6;
  shape.node = 3;
  shape.next_node_rows = true;
  shape.delta = 1e-12;
  std::mt19937 random(7);
  const RandomStageKkt kkt = MakeStageKkt(shape, &random);
  const Eigen::MatrixXd a = Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.values);
  Factored f;
  FactorKkt(kkt, &f);
  ExpectInertia(f, DenseInertia(a));
  EXPECT_EQ(f.result.delayed_rows, shape.stages - 1);
  EXPECT_EQ(f.result.growth_accepted, 0);
  EXPECT_LE(f.result.largest_growth, StageFactorOptions().growth_limit);
  EXPECT_LT(CheckSolve(f, a, &random).backward_error, 1e-14);
}

// Slack rows (a barrier term and -1 to a constraint row): those whose barrier term passes the
// threshold test against the -1 are eliminated first, the others stay in their stage's block;
// the inertia and the solution are the dense ones either way.
TEST(StageLdlt, SlackRowsAreLeavesWhereTheirPivotPassesTheThresholdTest) {
  StageKktShape shape;
  shape.stages = 10;
  shape.slacks = 6;
  shape.delta = 1e-9;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 random(seed);
    const RandomStageKkt kkt = MakeStageKkt(shape, &random);
    const Eigen::MatrixXd a = Dense(kkt.dimension, kkt.rows, kkt.cols, kkt.values);
    Factored f;
    FactorKkt(kkt, &f);
    ExpectInertia(f, DenseInertia(a));
    // Diagonals from 1e-6 to 1e2: about 3 in 8 pass u = 0.1 against the -1.
    const int slacks = kkt.slack_rows;
    ASSERT_GT(slacks, shape.stages * 4);
    EXPECT_GT(f.result.leaf_pivots, slacks / 8);
    EXPECT_LT(f.result.leaf_pivots, slacks * 6 / 8);
    const SolveCheck check = CheckSolve(f, a, &random);
    EXPECT_LT(check.backward_error, 1e-14);
    ExpectClaimedResidual(check);
    // Every slack a leaf (u = 1e-12): the same inertia, the residual refinement reaches.
    StageFactorOptions all_leaves;
    all_leaves.leaf_threshold = 1e-12;
    Factored g;
    FactorKkt(kkt, &g, all_leaves);
    EXPECT_GE(g.result.leaf_pivots, slacks);  // and variables in one constraint row alone
    ExpectInertia(g, DenseInertia(a));
    EXPECT_LT(CheckSolve(g, a, &random).backward_error, 1e-14);
  }
}

TEST(StageLdlt, APartitionWhoseStagesAreNotNeighboursIsRefused) {
  SymmetricMatrix matrix;
  Eigen::MatrixXd a = Toeplitz(6, 2.0, 1.0);
  a(0, 5) = a(5, 0) = 0.5;
  ASSERT_TRUE(SetDense(a, &matrix));
  StageLdlt ldlt;
  std::string error;
  EXPECT_FALSE(ldlt.Analyse(matrix, StagesInMatrixOrder({0, 2, 4, 6}), &error));
  EXPECT_NE(error.find("couples stages 2 and 0"), std::string::npos) << error;
  EXPECT_FALSE(ldlt.Analyse(matrix, {{0, 1, 2, 3, 4, 5}, {0, 2, 4, 5}}, &error));
  EXPECT_NE(error.find("stage_begin"), std::string::npos) << error;
  // The same matrix folded, in the order 0 5 1 4 2 3, is block tridiagonal.
  StagePartition reordered{{0, 5, 1, 4, 2, 3}, {0, 2, 4, 6}};
  ASSERT_TRUE(ldlt.Analyse(matrix, reordered, &error)) << error;
  const StageFactorResult result = ldlt.Factor(matrix, {});
  EXPECT_EQ(result.factor.positive_eigenvalues, DenseInertia(a).positive);
  EXPECT_EQ(result.factor.negative_eigenvalues, DenseInertia(a).negative);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0), x = b;
  ldlt.Solve(matrix, x.data());
  EXPECT_LT((a * x - b).lpNorm<Eigen::Infinity>(), 1e-14 * b.lpNorm<Eigen::Infinity>());
}

}  // namespace
}  // namespace stsopt::linear_solver
