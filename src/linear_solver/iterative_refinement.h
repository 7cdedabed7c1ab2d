// Iterative refinement of a solve against the matrix itself: recovers what a stable but growing
// pivot sequence loses, and keeps the best iterate if the residual stops falling.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {

struct SolveReport {
  int refinement_steps = 0;
  double relative_residual = 0;  // |b - A x|_inf / (|A|_inf |x|_inf + |b|_inf)
};

// A residual this small (relative, in the infinity norm) is as good as double precision gets.
constexpr double kResidualGoal = 1e-15;
constexpr int kMaxRefinementSteps = 5;

// Solves A x = b in place (b becomes x); `solve_once(v)` applies the factors' inverse to v in
// place. `residual` and `correction` are scratch vectors.
template <class SolveOnce>
SolveReport RefinedSolve(const SymmetricMatrix& matrix, double* b, SolveOnce solve_once,
                         std::vector<double>* residual, std::vector<double>* correction) {
  const int n = matrix.dimension();
  SolveReport report;
  const std::vector<double> rhs(b, b + n);
  double rhs_norm = 0;
  for (double v : rhs) rhs_norm = std::max(rhs_norm, std::abs(v));
  double matrix_norm = 0;  // the infinity norm, bounded by the largest row entry times n
  for (double m : matrix.row_max()) matrix_norm = std::max(matrix_norm, m);
  solve_once(b);
  residual->resize(n);
  correction->resize(n);
  std::vector<double> best(b, b + n);
  double best_residual = std::numeric_limits<double>::infinity();
  for (int step = 0;; ++step) {
    matrix.Multiply(b, residual->data());
    double residual_norm = 0, x_norm = 0;
    for (int i = 0; i < n; ++i) {
      (*residual)[i] = rhs[i] - (*residual)[i];
      residual_norm = std::max(residual_norm, std::abs((*residual)[i]));
      x_norm = std::max(x_norm, std::abs(b[i]));
    }
    const double denominator = matrix_norm * x_norm + rhs_norm;
    const double relative = denominator > 0 ? residual_norm / denominator : 0.0;
    if (!(relative < best_residual)) break;  // no longer improving: keep the best
    best_residual = relative;
    std::copy(b, b + n, best.begin());
    report.refinement_steps = step;
    if (relative <= kResidualGoal || step == kMaxRefinementSteps) break;
    std::copy(residual->begin(), residual->end(), correction->begin());
    solve_once(correction->data());
    for (int i = 0; i < n; ++i) b[i] += (*correction)[i];
  }
  std::copy(best.begin(), best.end(), b);
  report.relative_residual = best_residual;
  return report;
}

}  // namespace stsopt::linear_solver
