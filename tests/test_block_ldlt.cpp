// The LDL^T with 2x2 pivots fixed in the analysis (src/linear_solver/block_ldlt.*, the pairs from
// PairedAmdOrdering), ipopt-ldl's fast path: exact inertia against Eigen's dense eigenvalues,
// solutions against a dense LU, singular matrices reported singular, and IPOPT's stored KKT
// matrix from the paper, where 1x1 pivots meet a multiplier above 1e8.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <random>
#include <vector>

#include "kkt_test_matrices.h"
#include "linear_solver/amd_ordering.h"
#include "linear_solver/block_ldlt.h"
#include "linear_solver/pivoting_ldlt.h"
#include "linear_solver/sparse_ldlt.h"
#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {
namespace {

constexpr double kZeroTolerance = 1e-14;
constexpr double kWeakDiagonal = 1e-6;
constexpr double kGrowthLimit = 1e8;  // IPOPT's default ma27_pivtol, u = 1e-8

struct Factored {
  SymmetricMatrix matrix;
  BlockLdlt ldlt;
  FactorResult result;
};
void Factor(const Eigen::MatrixXd& a, Factored* f) {
  ASSERT_TRUE(SetDense(a, &f->matrix));
  f->ldlt.Analyse(f->matrix, PairedAmdOrdering(f->matrix, kWeakDiagonal));
  f->result = f->ldlt.Factor(f->matrix, kZeroTolerance, kGrowthLimit);
}

double ErrorAgainstDenseLu(const Factored& f, const Eigen::MatrixXd& a, std::mt19937* random) {
  return linear_solver::ErrorAgainstDenseLu(f.ldlt, f.matrix, a, random);
}
double BackwardError(const Factored& f, const Eigen::MatrixXd& a, std::mt19937* random) {
  return linear_solver::BackwardError(f.ldlt, f.matrix, a, random);
}

void ExpectExactInertia(const Factored& f, const Eigen::MatrixXd& a) {
  ASSERT_FALSE(f.result.singular);
  ASSERT_FALSE(f.result.unstable);
  const int negative = NegativeEigenvalues(a);
  EXPECT_EQ(f.result.negative_eigenvalues, negative);
  EXPECT_EQ(f.result.positive_eigenvalues, a.rows() - negative);
}

TEST(PairedAmdOrdering, PairsEachWeakRowAndCoversEveryRowOnce) {
  std::mt19937 random(4);
  const Eigen::MatrixXd k = StageKkt(8, 3, 2, 0.0, 0.0, false, &random);
  SymmetricMatrix matrix;
  ASSERT_TRUE(SetDense(k, &matrix));
  const std::vector<PivotGroup> groups = PairedAmdOrdering(matrix, kWeakDiagonal);
  std::vector<int> rows = Flatten(groups);
  std::sort(rows.begin(), rows.end());
  ASSERT_EQ(static_cast<int>(rows.size()), k.rows());
  for (int r = 0; r < k.rows(); ++r) ASSERT_EQ(rows[r], r);
  // Every constraint row (zero diagonal) is in a pair, with a row it has an entry in.
  const int primal = 9 * 3 + 8 * 2;
  int pairs = 0;
  for (const PivotGroup& g : groups) {
    if (g[1] < 0) {
      EXPECT_LT(g[0], primal) << "a constraint row left single";
      continue;
    }
    ++pairs;
    EXPECT_NE(k(g[0], g[1]), 0.0);
  }
  EXPECT_EQ(pairs, 8 * 3);
}

TEST(BlockLdlt, SwapBlocksNeedTheirTwoByTwoPivots) {
  // Every 1x1 pivot on a zero diagonal is zero, the pairs are exact.
  const Eigen::MatrixXd a = SwapBlocksMatrix();
  Factored f;
  Factor(a, &f);
  ExpectExactInertia(f, a);
  EXPECT_EQ(f.result.negative_eigenvalues, 3);
  EXPECT_EQ(f.ldlt.two_by_two_pivots(), 3);
  std::mt19937 random(1);
  EXPECT_LT(ErrorAgainstDenseLu(f, a, &random), 1e-13);
}

TEST(BlockLdlt, StageKktsGetExactInertiaAndDenseSolutions) {
  // Zero and tiny (IPOPT's late delta_c) constraint blocks, definite and indefinite Hessians,
  // rows spread over 4 decades; variables with a tiny diagonal (a small barrier term, no
  // Hessian) as well.
  std::mt19937 random(11);
  int cases = 0;
  for (double delta : {0.0, 1e-11}) {
    for (bool indefinite : {false, true}) {
      for (double row_scale : {0.0, 2.0}) {
        for (int trial = 0; trial < 3; ++trial) {
          Eigen::MatrixXd k = StageKkt(12, 4, 2, row_scale, delta, indefinite, &random);
          if (trial == 2)
            for (int s = 0; s < 12; ++s) {
              const int u = s * 6 + 4;  // the first input of stage s: no diagonal left
              k(u, u) = 1e-11 * k.row(u).cwiseAbs().maxCoeff();
            }
          Factored f;
          Factor(k, &f);
          ExpectExactInertia(f, k);
          EXPECT_LT(ErrorAgainstDenseLu(f, k, &random), row_scale == 0 ? 1e-10 : 1e-7)
              << "delta " << delta << " indefinite " << indefinite << " scale " << row_scale;
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 24);
}

TEST(BlockLdlt, RankDeficientMatricesAreReportedSingular) {
  std::mt19937 random(3);
  Eigen::MatrixXd k = StageKkt(6, 3, 1, 0, 0.0, false, &random);
  const int primal = 7 * 3 + 6 * 1, r0 = primal + 4, r1 = primal + 5;
  k.row(r1) = k.row(r0);  // two equal constraint rows
  k.col(r1) = k.col(r0);
  Factored f;
  Factor(k, &f);
  EXPECT_TRUE(f.result.singular || f.result.unstable);
  EXPECT_LT(f.result.rank, k.rows());
  Eigen::MatrixXd empty_row = Eigen::MatrixXd::Identity(3, 3);
  empty_row(1, 1) = 0;
  Factor(empty_row, &f);
  EXPECT_TRUE(f.result.singular);
}

TEST(BlockLdlt, PivotSequenceOfThePivotingFactorizationPassesOnANearbyMatrix) {
  // ipopt-ldl's fall-back: the pivots the threshold-pivoting factorization took become the
  // fixed pivots of the next factorizations. On the paper's stored KKT matrix and on a copy
  // with every value moved by up to 1e-3 (relative), they pass the test at u = 1e-8 with the
  // dense inertia and a backward error at rounding level (the matrix's condition is ~1e20).
  StoredKkt kkt;
  ASSERT_TRUE(ReadStoredKkt(kPaperKkt, &kkt)) << kPaperKkt;
  SymmetricMatrix matrix;
  ASSERT_TRUE(kkt.Set(&matrix));
  PivotingLdlt pivoting;
  pivoting.Analyse(matrix, Flatten(PairedAmdOrdering(matrix, kWeakDiagonal)));
  const FactorResult pivoted = pivoting.Factor(matrix, 1e-6, kZeroTolerance);
  ASSERT_FALSE(pivoted.singular);
  const std::vector<PivotGroup> sequence = pivoting.PivotSequence();
  ASSERT_EQ(static_cast<int>(Flatten(sequence).size()), matrix.dimension());
  std::mt19937 random(8);
  std::uniform_real_distribution<double> change(-1e-3, 1e-3);
  for (bool perturbed : {false, true}) {
    Factored f;
    std::vector<double> v = kkt.triplets.values;
    if (perturbed)
      for (double& x : v) x *= 1.0 + change(random);
    ASSERT_TRUE(kkt.Set(&f.matrix, &v));
    const Eigen::MatrixXd a = kkt.Dense(&v);
    f.ldlt.Analyse(f.matrix, sequence);
    f.result = f.ldlt.Factor(f.matrix, kZeroTolerance, kGrowthLimit);
    ExpectExactInertia(f, a);
    EXPECT_EQ(f.result.negative_eigenvalues, pivoted.negative_eigenvalues);
    EXPECT_LT(BackwardError(f, a, &random), 1e-14) << perturbed;
  }
}

TEST(BlockLdlt, PaperKktPassesTheThresholdTestWhereOneByOnePivotsDoNot) {
  StoredKkt kkt;
  ASSERT_TRUE(ReadStoredKkt(kPaperKkt, &kkt)) << kPaperKkt;
  Factored f;
  ASSERT_TRUE(kkt.Set(&f.matrix));
  const Eigen::MatrixXd dense = kkt.Dense();
  // What ipopt-ldl's fast path did before: 1x1 pivots in the matched order meet a multiplier
  // above 1e8 and every factorization fell back to pivoting.
  SparseLdlt one_by_one;
  one_by_one.Analyse(f.matrix, MatchedAmdOrdering(f.matrix, 1e-8));
  EXPECT_TRUE(one_by_one.Factor(f.matrix, kZeroTolerance, kGrowthLimit).unstable);
  f.ldlt.Analyse(f.matrix, PairedAmdOrdering(f.matrix, kWeakDiagonal));
  f.result = f.ldlt.Factor(f.matrix, kZeroTolerance, kGrowthLimit);
  ExpectExactInertia(f, dense);
  EXPECT_EQ(f.result.negative_eigenvalues, 440);  // one per constraint
  // Fill near the 1x1 factorization's in the matched order (measured 1.7x).
  EXPECT_LE(f.ldlt.factor_nonzeros(), 2.0 * one_by_one.factor_nonzeros());
  std::mt19937 random(2);
  EXPECT_LT(BackwardError(f, dense, &random), 1e-14);
}

}  // namespace
}  // namespace stsopt::linear_solver
