// The sparse LDL^T behind the ipopt-ldl backend (src/linear_solver): inertia against eigenvalues
// computed densely by Eigen, solutions against a dense LU, singularity reported, and the MA27
// entry points IPOPT calls, with two instances alive at once.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <random>
#include <vector>

#include "linear_solver/amd_ordering.h"
#include "linear_solver/ma27_api.h"
#include "linear_solver/sparse_ldlt.h"
#include "linear_solver/symmetric_matrix.h"
#include "kkt_test_matrices.h"

namespace stsopt::linear_solver {
namespace {

struct Factored {
  SymmetricMatrix matrix;
  SparseLdlt ldlt;
  FactorResult result;
};
void Factor(const Eigen::MatrixXd& a, Factored* f) {
  ASSERT_TRUE(SetDense(a, &f->matrix));
  f->ldlt.Analyse(f->matrix, AmdOrdering(f->matrix));
  f->result = f->ldlt.Factor(f->matrix, 1e-14);
}

// max |x - x_ref| / max |x_ref| for A x = b, b from a known x_ref.
double SolveError(const Factored& f, const Eigen::MatrixXd& a, std::mt19937* random) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd x_ref(a.rows());
  for (int i = 0; i < a.rows(); ++i) x_ref[i] = normal(*random);
  Eigen::VectorXd x = a * x_ref;
  f.ldlt.Solve(f.matrix, x.data());
  return (x - x_ref).lpNorm<Eigen::Infinity>() / x_ref.lpNorm<Eigen::Infinity>();
}

TEST(SparseLdlt, InertiaOfDenseMatricesWithKnownEigenvalues) {
  std::mt19937 random(7);
  std::normal_distribution<double> normal;
  const std::vector<std::vector<double>> spectra = {
      {3, 1, 0.5, -0.2, -2, -7}, {-1, -1, -1, 2, 1e-3, -1e-3}, {5, 4, 3, 2, 1, 0.1}};
  for (const std::vector<double>& spectrum : spectra) {
    const int n = spectrum.size();
    Eigen::MatrixXd g(n, n);
    for (int i = 0; i < n * n; ++i) g.data()[i] = normal(random);
    const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ();
    const Eigen::VectorXd lambda = Eigen::Map<const Eigen::VectorXd>(spectrum.data(), n);
    const Eigen::MatrixXd a = q * lambda.asDiagonal() * q.transpose();
    Factored f;
    Factor(a, &f);
    ASSERT_FALSE(f.result.singular);
    const int expected = static_cast<int>((lambda.array() < 0).count());
    EXPECT_EQ(f.result.negative_eigenvalues, expected);
    EXPECT_EQ(f.result.positive_eigenvalues, n - expected);
    EXPECT_LT(SolveError(f, a, &random), 1e-10);
  }
}

TEST(SparseLdlt, InertiaOfKktMatrixIsThatOfTheReducedHessianPlusConstraints) {
  // [H J^T; J -delta I]: H = diag(1, -1, 1) is indefinite, but on the null space of J = [0 0 1]
  // it is diag(1, -1): one negative eigenvalue there plus one per constraint, 2 in all.
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(4, 4);
  k.diagonal() << 1, -1, 1, -1e-8;
  k(3, 2) = k(2, 3) = 1;
  Factored f;
  Factor(k, &f);
  ASSERT_FALSE(f.result.singular);
  EXPECT_EQ(f.result.negative_eigenvalues, 2);
  EXPECT_EQ(NegativeEigenvalues(k), 2);
}

TEST(SparseLdlt, SolvesRandomStageSystemsLikeADenseLu) {
  std::mt19937 random(11);
  struct Case {
    double row_scale, delta;
    bool indefinite;
    double tolerance;
  };
  // Well conditioned, indefinite Hessian blocks, and rows spread over 1e-3 .. 1e3.
  int zero_pivot_stops = 0;
  for (const Case& c : {Case{0, 1e-8, false, 1e-10}, Case{0, 1e-8, true, 1e-9},
                        Case{3, 1e-8, false, 1e-6}, Case{0, 0.0, false, 1e-10}}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::MatrixXd k = StageKkt(12, 4, 2, c.row_scale, c.delta, c.indefinite, &random);
      Factored f;
      Factor(k, &f);
      // Without a constraint diagonal, a constraint row ordered before its variables has a zero
      // pivot: reported singular (IPOPT then sets delta_c). Never a wrong inertia.
      if (c.delta == 0.0 && f.result.singular) {
        ++zero_pivot_stops;
        continue;
      }
      ASSERT_FALSE(f.result.singular) << "case delta " << c.delta << " trial " << trial;
      EXPECT_EQ(f.result.negative_eigenvalues, NegativeEigenvalues(k));
      EXPECT_LT(SolveError(f, k, &random), c.tolerance) << "row scale " << c.row_scale;
    }
  }
  EXPECT_LT(zero_pivot_stops, 5);  // the delta = 0 case must still be checked at least once
}

TEST(SparseLdlt, RankDeficientConstraintBlockIsReportedSingular) {
  // Two dynamics rows made equal: the Jacobian loses rank, the KKT matrix (with a zero
  // constraint block) is singular, and no inertia may be claimed.
  std::mt19937 random(3);
  Eigen::MatrixXd k = StageKkt(6, 3, 1, 0, 0.0, false, &random);
  const int primal = 7 * 3 + 6 * 1, r0 = primal + 4, r1 = primal + 5;
  k.row(r1) = k.row(r0);
  k.col(r1) = k.col(r0);
  EXPECT_LT(Eigen::FullPivLU<Eigen::MatrixXd>(k).rank(), k.rows());
  Factored f;
  Factor(k, &f);
  EXPECT_TRUE(f.result.singular);
  EXPECT_LT(f.result.rank, k.rows());
}

TEST(SparseLdlt, ZeroPivotIsReportedSingularNotDividedBy) {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(3, 3);
  k(0, 0) = 1;
  k(1, 1) = 0;  // an empty row and column: singular
  k(2, 2) = -2;
  Factored f;
  Factor(k, &f);
  EXPECT_TRUE(f.result.singular);
}

TEST(Ma27Api, TwoInstancesCoexistAndSumDuplicateTriplets) {
  InstallMa27Api();
  const Ma27InstanceScope scope;
  // Instance 1: [[2, 1], [1, -3]], the (2, 1) entry split into two duplicates and given once in
  // the upper triangle. Instance 2: diag(4, 5, -6).
  int n1 = 2, nz1 = 4;
  const int irn1[] = {1, 1, 2, 2}, jcn1[] = {1, 2, 1, 2};
  double a1[] = {2, 0.25, 0.75, -3};
  int n2 = 3, nz2 = 3;
  const int irn2[] = {1, 2, 3}, jcn2[] = {1, 2, 3};
  double a2[] = {4, 5, -6};
  int icntl[30];
  double cntl[5];
  stsopt_ma27id(icntl, cntl);
  int ikeep1[6], ikeep2[9], iw1[2], iw2[2], scratch[6], nsteps, iflag = 0, info[20], maxfrt;
  int liw = 2;
  double ops;
  stsopt_ma27ad(&n1, &nz1, irn1, jcn1, iw1, &liw, ikeep1, scratch, &nsteps, &iflag, icntl, cntl,
                info, &ops);
  ASSERT_EQ(info[0], 0);
  stsopt_ma27ad(&n2, &nz2, irn2, jcn2, iw2, &liw, ikeep2, scratch, &nsteps, &iflag, icntl, cntl,
                info, &ops);
  ASSERT_EQ(info[0], 0);
  int la1 = nz1, la2 = nz2;
  stsopt_ma27bd(&n1, &nz1, irn1, jcn1, a1, &la1, iw1, &liw, ikeep1, &nsteps, &maxfrt, scratch,
                icntl, cntl, info);
  ASSERT_EQ(info[0], 0);
  EXPECT_EQ(info[14], 1);  // eigenvalues of [[2, 1], [1, -3]]: one negative
  stsopt_ma27bd(&n2, &nz2, irn2, jcn2, a2, &la2, iw2, &liw, ikeep2, &nsteps, &maxfrt, scratch,
                icntl, cntl, info);
  ASSERT_EQ(info[0], 0);
  EXPECT_EQ(info[14], 1);
  double w[1];
  double rhs1[] = {2 * 1 + 1 * 2, 1 * 1 - 3 * 2};  // x = (1, 2)
  double rhs2[] = {4, 10, -18};                     // x = (1, 2, 3)
  stsopt_ma27cd(&n1, a1, &la1, iw1, &liw, w, &maxfrt, rhs1, scratch, &nsteps, icntl, cntl);
  stsopt_ma27cd(&n2, a2, &la2, iw2, &liw, w, &maxfrt, rhs2, scratch, &nsteps, icntl, cntl);
  EXPECT_NEAR(rhs1[0], 1, 1e-14);
  EXPECT_NEAR(rhs1[1], 2, 1e-14);
  EXPECT_NEAR(rhs2[0], 1, 1e-14);
  EXPECT_NEAR(rhs2[1], 2, 1e-14);
  EXPECT_NEAR(rhs2[2], 3, 1e-14);
}

TEST(Ma27Api, SingularMatrixReportsInfoThree) {
  InstallMa27Api();
  const Ma27InstanceScope scope;
  int n = 2, nz = 3;
  const int irn[] = {1, 2, 2}, jcn[] = {1, 1, 2};
  double a[] = {1, 1, 1};  // [[1, 1], [1, 1]]: rank 1
  int icntl[30], ikeep[6], iw[2], scratch[4], nsteps, iflag = 0, info[20], maxfrt, liw = 2, la = 3;
  double cntl[5], ops;
  stsopt_ma27id(icntl, cntl);
  stsopt_ma27ad(&n, &nz, irn, jcn, iw, &liw, ikeep, scratch, &nsteps, &iflag, icntl, cntl, info,
                &ops);
  stsopt_ma27bd(&n, &nz, irn, jcn, a, &la, iw, &liw, ikeep, &nsteps, &maxfrt, scratch, icntl,
                cntl, info);
  EXPECT_EQ(info[0], 3);
  EXPECT_EQ(info[1], 1);
}

}  // namespace
}  // namespace stsopt::linear_solver
