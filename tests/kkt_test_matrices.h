// Test matrices for the sparse LDL^T factorizations (tests/test_sparse_ldlt.cpp,
// tests/test_pivoting_ldlt.cpp): MA27 triplets of a dense matrix, the dense inertia, and KKT
// matrices with a transcription's stage structure.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {

// The lower triangle of a dense symmetric matrix as MA27 triplets (1-based), exact zeros off
// the diagonal left out (the diagonal always given, as IPOPT does).
struct Triplets {
  std::vector<int> rows, cols;
  std::vector<double> values;
};
inline Triplets LowerTriplets(const Eigen::MatrixXd& a) {
  Triplets t;
  for (int j = 0; j < a.cols(); ++j)
    for (int i = j; i < a.rows(); ++i) {
      if (i != j && a(i, j) == 0.0) continue;
      t.rows.push_back(i + 1);
      t.cols.push_back(j + 1);
      t.values.push_back(a(i, j));
    }
  return t;
}

// `matrix` set to the dense `a` (pattern and values) through its MA27 triplets.
inline bool SetDense(const Eigen::MatrixXd& a, SymmetricMatrix* matrix) {
  const Triplets t = LowerTriplets(a);
  int bad = 0;
  if (!matrix->SetPattern(a.rows(), t.rows.size(), t.rows.data(), t.cols.data(), &bad))
    return false;
  matrix->SetValues(t.values.data());
  return true;
}

inline int NegativeEigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(a).eigenvalues();
  return static_cast<int>((eigenvalues.array() < 0).count());
}

// A KKT matrix with the stage structure of a transcription: per stage, states x_k (shared with
// the next stage), inputs u_k, and dynamics rows x_k+1 = A x_k + B u_k; H block-diagonal.
// `row_scale` spreads the rows' magnitudes (a congruence, so the inertia is kept) to make it
// badly conditioned; `delta` is the constraint block's diagonal (-delta).
inline Eigen::MatrixXd StageKkt(int stages, int nx, int nu, double row_scale, double delta,
                         bool indefinite_hessian, std::mt19937* random) {
  std::normal_distribution<double> normal;
  const int primal = (stages + 1) * nx + stages * nu, rows = stages * nx;
  const int n = primal + rows;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
  for (int s = 0; s < stages; ++s) {
    const int x0 = s * (nx + nu), u0 = x0 + nx, x1 = u0 + nu, c0 = primal + s * nx;
    const int block = nx + nu;
    Eigen::MatrixXd g(block, block);
    for (int i = 0; i < block * block; ++i) g.data()[i] = normal(*random);
    Eigen::MatrixXd h = g * g.transpose() / block + 0.1 * Eigen::MatrixXd::Identity(block, block);
    if (indefinite_hessian) h(0, 0) -= 3.0;
    k.block(x0, x0, block, block) += h;
    for (int i = 0; i < nx; ++i) {
      for (int j = 0; j < block; ++j) k(c0 + i, x0 + j) = k(x0 + j, c0 + i) = normal(*random);
      k(c0 + i, x1 + i) = k(x1 + i, c0 + i) = -1.0;
      k(c0 + i, c0 + i) = -delta;
    }
  }
  k.block(stages * (nx + nu), stages * (nx + nu), nx, nx) += Eigen::MatrixXd::Identity(nx, nx);
  Eigen::VectorXd scale(n);
  std::uniform_real_distribution<double> exponent(-row_scale, row_scale);
  for (int i = 0; i < n; ++i) scale[i] = std::pow(10.0, exponent(*random));
  return scale.asDiagonal() * k * scale.asDiagonal();
}

}  // namespace stsopt::linear_solver
