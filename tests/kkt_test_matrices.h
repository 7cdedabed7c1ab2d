// Test matrices for the sparse LDL^T factorizations (tests/test_sparse_ldlt.cpp,
// tests/test_pivoting_ldlt.cpp): MA27 triplets of a dense matrix, the dense inertia, and KKT
// matrices with a transcription's stage structure.
#pragma once

#include <Eigen/Dense>

#include <cmath>
#include <fstream>
#include <random>
#include <string>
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

// diag(2, 3) plus three [[0, b], [b, 0]] blocks (eigenvalues +-b), coupled weakly to the first
// rows: every zero diagonal needs a 2x2 pivot, a 1x1 pivot on it is zero. 3 negative
// eigenvalues.
inline Eigen::MatrixXd SwapBlocksMatrix() {
  const int n = 8;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  a(0, 0) = 2;
  a(1, 1) = 3;
  for (int k = 0; k < 3; ++k) {
    const int i = 2 + 2 * k;
    a(i, i + 1) = a(i + 1, i) = 1.0 + k;
    a(i, k % 2) = a(k % 2, i) = 0.1;
  }
  return a;
}

// IPOPT's KKT matrix at iteration ~80 of the paper at N 20, alpha 0.99 with the ipopt-ldl
// backend (mu 1e-11, delta_c about 1e-11): MA27 triplets "n nz" then "i j value" lines.
// The 1x1 factorization in AMD order counts 441 negative eigenvalues, the matrix has 440.
constexpr char kPaperKkt[] = STSOPT_SOURCE_DIR
    "/tests/data/kkt_paper_n20_alpha099_late_iteration_wrong_inertia_without_pivoting.txt";

struct StoredKkt {
  int dimension = 0;
  Triplets triplets;
  // `matrix` set to these triplets with `values` (the stored ones if null); false if invalid.
  bool Set(SymmetricMatrix* matrix, const std::vector<double>* values = nullptr) const {
    int bad = 0;
    if (!matrix->SetPattern(dimension, triplets.rows.size(), triplets.rows.data(),
                            triplets.cols.data(), &bad))
      return false;
    matrix->SetValues((values ? *values : triplets.values).data());
    return true;
  }
  Eigen::MatrixXd Dense(const std::vector<double>* values = nullptr) const {
    const std::vector<double>& v = values ? *values : triplets.values;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(dimension, dimension);
    for (size_t t = 0; t < v.size(); ++t) {
      const int i = triplets.rows[t] - 1, j = triplets.cols[t] - 1;
      a(i, j) += v[t];
      if (i != j) a(j, i) += v[t];
    }
    return a;
  }
};
// False if the file cannot be read.
inline bool ReadStoredKkt(const std::string& path, StoredKkt* kkt) {
  std::ifstream in(path);
  int nz = 0;
  in >> kkt->dimension >> nz;
  kkt->triplets.rows.resize(nz);
  kkt->triplets.cols.resize(nz);
  kkt->triplets.values.resize(nz);
  for (int t = 0; t < nz; ++t)
    in >> kkt->triplets.rows[t] >> kkt->triplets.cols[t] >> kkt->triplets.values[t];
  return static_cast<bool>(in);
}

// max |x - x_dense| / max |x_dense| for A x = b with a random b, x_dense from a dense LU;
// `ldlt` has factored `matrix`, which holds `a`.
template <class Ldlt>
double ErrorAgainstDenseLu(const Ldlt& ldlt, const SymmetricMatrix& matrix,
                           const Eigen::MatrixXd& a, std::mt19937* random) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd b(a.rows());
  for (int i = 0; i < a.rows(); ++i) b[i] = normal(*random);
  const Eigen::VectorXd x_dense = Eigen::FullPivLU<Eigen::MatrixXd>(a).solve(b);
  Eigen::VectorXd x = b;
  ldlt.Solve(matrix, x.data());
  return (x - x_dense).lpNorm<Eigen::Infinity>() / x_dense.lpNorm<Eigen::Infinity>();
}

// |A x - b| / (|A| |x| + |b|) (infinity norms) for A x = b with a random b.
template <class Ldlt>
double BackwardError(const Ldlt& ldlt, const SymmetricMatrix& matrix, const Eigen::MatrixXd& a,
                     std::mt19937* random) {
  std::normal_distribution<double> normal;
  Eigen::VectorXd b(a.rows());
  for (int i = 0; i < a.rows(); ++i) b[i] = normal(*random);
  Eigen::VectorXd x = b;
  ldlt.Solve(matrix, x.data());
  return (a * x - b).lpNorm<Eigen::Infinity>() /
         (a.lpNorm<Eigen::Infinity>() * x.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>());
}

}  // namespace stsopt::linear_solver
