// The threshold-pivoting sparse LDL^T behind the ipopt-ldl backend: exact inertia (against
// Eigen's dense eigenvalues) on matrices where 1x1 pivots in a fixed order fail, solutions
// against a dense LU, and singular matrices still reported singular.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "kkt_test_matrices.h"
#include "linear_solver/amd_ordering.h"
#include "linear_solver/pivoting_ldlt.h"
#include "linear_solver/sparse_ldlt.h"
#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {
namespace {

constexpr double kThreshold = 0.01;
constexpr double kZeroTolerance = 1e-14;
constexpr double kTinyDiagonal = 1e-8;

struct Factored {
  SymmetricMatrix matrix;
  PivotingLdlt ldlt;
  FactorResult result;
};
void Factor(const Eigen::MatrixXd& a, Factored* f) {
  ASSERT_TRUE(SetDense(a, &f->matrix));
  f->ldlt.Analyse(f->matrix, AmdOrdering(f->matrix));
  f->result = f->ldlt.Factor(f->matrix, kThreshold, kZeroTolerance);
}

// What the 1x1-pivot factorization in the same (AMD) order makes of `a`.
FactorResult FactorWithoutPivoting(const Eigen::MatrixXd& a) {
  SymmetricMatrix matrix;
  SetDense(a, &matrix);
  SparseLdlt ldlt;
  ldlt.Analyse(matrix, AmdOrdering(matrix));
  return ldlt.Factor(matrix, kZeroTolerance);
}

double ErrorAgainstDenseLu(const Factored& f, const Eigen::MatrixXd& a, std::mt19937* random) {
  return linear_solver::ErrorAgainstDenseLu(f.ldlt, f.matrix, a, random);
}

void ExpectExactInertia(const Factored& f, const Eigen::MatrixXd& a) {
  ASSERT_FALSE(f.result.singular);
  const int negative = NegativeEigenvalues(a);
  EXPECT_EQ(f.result.negative_eigenvalues, negative);
  EXPECT_EQ(f.result.positive_eigenvalues, a.rows() - negative);
}

TEST(PivotingLdlt, SwapBlocksEmbeddedInAKktMatrixGetExactInertia) {
  const Eigen::MatrixXd a = SwapBlocksMatrix();
  EXPECT_TRUE(FactorWithoutPivoting(a).singular);  // what the 1x1 factorization reports
  Factored f;
  Factor(a, &f);
  ExpectExactInertia(f, a);
  EXPECT_EQ(f.result.negative_eigenvalues, 3);
  EXPECT_GE(f.ldlt.statistics().two_by_two_pivots, 1);
  std::mt19937 random(1);
  EXPECT_LT(ErrorAgainstDenseLu(f, a, &random), 1e-13);
}

TEST(PivotingLdlt, SaddlePointWithZeroLeadingBlock) {
  // [0 B^T; B C], B square and nonsingular: n positive and n negative eigenvalues whatever C.
  std::mt19937 random(5);
  std::normal_distribution<double> normal;
  const int half = 10;
  int failures_without_pivoting = 0;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * half, 2 * half);
    for (int i = 0; i < half; ++i) {
      a(half + i, i) = a(i, half + i) = 1.0 + std::abs(normal(random));
      if (i + 1 < half) a(half + i, i + 1) = a(i + 1, half + i) = normal(random);
      a(half + i, half + i) = normal(random);
    }
    failures_without_pivoting += FactorWithoutPivoting(a).singular;
    Factored f;
    Factor(a, &f);
    ExpectExactInertia(f, a);
    EXPECT_EQ(f.result.negative_eigenvalues, half);
    EXPECT_LT(ErrorAgainstDenseLu(f, a, &random), 1e-11);
  }
  EXPECT_GT(failures_without_pivoting, 0);
}

TEST(PivotingLdlt, StageKktWithZeroConstraintBlockNeverStopsAndHasExactInertia) {
  // A zero constraint block: every constraint row's pivot is zero until its variables are
  // eliminated (AMD usually orders those first; pivoting must not rely on it).
  std::mt19937 random(11);
  for (bool indefinite : {false, true}) {
    for (double row_scale : {0.0, 2.0}) {
      for (int trial = 0; trial < 4; ++trial) {
        const Eigen::MatrixXd k = StageKkt(12, 4, 2, row_scale, 0.0, indefinite, &random);
        Factored f;
        Factor(k, &f);
        ExpectExactInertia(f, k);
        EXPECT_LT(ErrorAgainstDenseLu(f, k, &random), row_scale == 0 ? 1e-10 : 1e-7)
            << "indefinite " << indefinite << " row scale " << row_scale;
      }
    }
  }
}

TEST(PivotingLdlt, TinyConstraintDiagonalDoesNotFlipTheInertia) {
  // IPOPT's late iterations: delta_c about 1e-11 on the constraint rows and barrier terms of
  // 1e-11 on some variables. A tiny pivot taken as 1x1 makes growth that can flip signs.
  std::mt19937 random(23);
  for (int trial = 0; trial < 6; ++trial) {
    Eigen::MatrixXd k = StageKkt(10, 3, 2, 1.0, 1e-11, trial % 2 == 1, &random);
    for (int i = 0; i < 10; ++i) k(3 * i, 3 * i) += 1e-11;
    Factored f;
    Factor(k, &f);
    ExpectExactInertia(f, k);
    EXPECT_LT(ErrorAgainstDenseLu(f, k, &random), 1e-6);
  }
}

TEST(PivotingLdlt, RandomSparseKktWithZeroDiagonalBlocksSolvesLikeADenseLu) {
  // [H J^T; J 0], H sparse with zero diagonal entries, J with a few entries a row.
  std::mt19937 random(31);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform;
  for (int trial = 0; trial < 10; ++trial) {
    const int nv = 30, nc = 12, n = nv + nc;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < nv; ++i) {
      if (uniform(random) < 0.6) a(i, i) = normal(random);  // else a zero diagonal
      for (int j = 0; j < i; ++j)
        if (uniform(random) < 0.08) a(i, j) = a(j, i) = normal(random);
    }
    for (int r = 0; r < nc; ++r) {
      a(nv + r, r) = a(r, nv + r) = 1.0 + uniform(random);  // full row rank
      for (int e = 0; e < 3; ++e) {
        const int j = static_cast<int>(uniform(random) * nv);
        a(nv + r, j) = a(j, nv + r) = normal(random);
      }
    }
    if (Eigen::FullPivLU<Eigen::MatrixXd>(a).rank() < n) continue;
    Factored f;
    Factor(a, &f);
    ExpectExactInertia(f, a);
    const double condition = [&] {
      const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
      return s[0] / s[n - 1];
    }();
    EXPECT_LT(ErrorAgainstDenseLu(f, a, &random), 1e-14 * condition + 1e-12) << trial;
  }
}

TEST(PivotingLdlt, RankDeficientMatricesAreReportedSingular) {
  std::mt19937 random(3);
  Eigen::MatrixXd k = StageKkt(6, 3, 1, 0, 0.0, false, &random);
  const int primal = 7 * 3 + 6 * 1, r0 = primal + 4, r1 = primal + 5;
  k.row(r1) = k.row(r0);
  k.col(r1) = k.col(r0);
  Factored f;
  Factor(k, &f);
  EXPECT_TRUE(f.result.singular);
  EXPECT_LT(f.result.rank, k.rows());
  Eigen::MatrixXd empty_row = Eigen::MatrixXd::Identity(3, 3);
  empty_row(1, 1) = 0;
  Factor(empty_row, &f);
  EXPECT_TRUE(f.result.singular);
}

void ReadPaperKkt(SymmetricMatrix* matrix, Eigen::MatrixXd* dense) {
  StoredKkt kkt;
  ASSERT_TRUE(ReadStoredKkt(kPaperKkt, &kkt)) << kPaperKkt;
  ASSERT_TRUE(kkt.Set(matrix));
  *dense = kkt.Dense();
}

TEST(PivotingLdlt, PaperKktGetsExactInertiaWithFillNearTheOneByOneFactorization) {
  SymmetricMatrix matrix;
  Eigen::MatrixXd dense;
  ReadPaperKkt(&matrix, &dense);
  const int negative = NegativeEigenvalues(dense);
  ASSERT_EQ(negative, 440);  // one per constraint: IPOPT's expected inertia
  SparseLdlt static_ldlt;
  static_ldlt.Analyse(matrix, AmdOrdering(matrix));
  const FactorResult static_result = static_ldlt.Factor(matrix, kZeroTolerance);
  ASSERT_FALSE(static_result.singular);
  EXPECT_EQ(static_result.negative_eigenvalues, 441);  // what this matrix reproduces
  const double static_fill = static_ldlt.factor_nonzeros();
  // Partners next in the order and delays only as far as the parent: before, a partner
  // anywhere and a delay to the end gave 13x (u = 0.01) and 8x (u = 1e-8) this fill.
  struct Case {
    bool matched_order;
    double threshold, max_fill_ratio;
  };
  for (const Case& c : {Case{false, 0.01, 5.0}, Case{false, 1e-8, 4.0}, Case{true, 0.01, 4.0},
                        Case{true, 1e-8, 2.0}}) {
    PivotingLdlt ldlt;
    ldlt.Analyse(matrix, c.matched_order ? MatchedAmdOrdering(matrix, kTinyDiagonal)
                                         : AmdOrdering(matrix));
    const FactorResult result = ldlt.Factor(matrix, c.threshold, kZeroTolerance);
    ASSERT_FALSE(result.singular);
    EXPECT_EQ(result.negative_eigenvalues, negative) << c.matched_order << " " << c.threshold;
    EXPECT_LE(ldlt.factor_nonzeros(), c.max_fill_ratio * static_fill)
        << c.matched_order << " " << c.threshold;
    // The normwise backward error of a solve, against the dense matrix.
    std::mt19937 random(2);
    EXPECT_LT(BackwardError(ldlt, matrix, dense, &random), 1e-14)
        << c.matched_order << " " << c.threshold;
  }
}

TEST(MatchedAmdOrdering, PaperKktKeepsConstraintRowsAfterTheirVariables) {
  // In the matched order even the 1x1 factorization finds the inertia of this matrix, which it
  // misses by one in plain AMD order (the test above).
  SymmetricMatrix matrix;
  Eigen::MatrixXd dense;
  ReadPaperKkt(&matrix, &dense);
  const std::vector<int> order = MatchedAmdOrdering(matrix, kTinyDiagonal);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int k = 0; k < matrix.dimension(); ++k) ASSERT_EQ(sorted[k], k);  // a permutation
  SparseLdlt ldlt;
  ldlt.Analyse(matrix, order);
  const FactorResult result = ldlt.Factor(matrix, kZeroTolerance);
  ASSERT_FALSE(result.singular);
  EXPECT_EQ(result.negative_eigenvalues, NegativeEigenvalues(dense));
}

}  // namespace
}  // namespace stsopt::linear_solver
