// Sparse LDL^T of a symmetric indefinite matrix in a fixed elimination order, with 1x1 pivots
// (up-looking, row by row of L, on the elimination tree). It gives the inertia by Sylvester's law
// of inertia as long as no pivot is tiny: a pivot below `pivot_tolerance` times its row's
// largest original entry stops the factorization and reports the matrix singular, so that the
// caller (IPOPT) regularizes it, rather than carrying a huge multiplier into the factor. The
// solve refines iteratively against the matrix itself, which recovers what an unlucky (stable
// but growing) pivot sequence loses.
#pragma once

#include <limits>
#include <vector>

#include "linear_solver/iterative_refinement.h"
#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {

struct FactorResult {
  bool singular = false;
  int rank = 0;                 // pivots accepted before a tiny one (the dimension if none)
  int negative_eigenvalues = 0;
  int positive_eigenvalues = 0;
  // Stopped at a multiplier |l_ij| above the growth limit (the threshold test |d_j| >= u
  // max_i |a_ij| fails for u = 1 / limit): the caller should factor with pivoting instead.
  bool unstable = false;
};

class SparseLdlt {
 public:
  // The symbolic factorization of `matrix`'s pattern in elimination order `order`.
  void Analyse(const SymmetricMatrix& matrix, std::vector<int> order);
  // With a finite `growth_limit`, a multiplier above it stops the factorization (`unstable`):
  // a column that passes is exactly what threshold pivoting with u = 1 / growth_limit keeps.
  FactorResult Factor(const SymmetricMatrix& matrix, double pivot_tolerance,
                      double growth_limit = std::numeric_limits<double>::infinity());
  // Solves A x = b in place (b becomes x), refining against `matrix` (the one factored).
  SolveReport Solve(const SymmetricMatrix& matrix, double* b) const;

  int dimension() const { return static_cast<int>(order_.size()); }
  long long factor_nonzeros() const { return column_start_.empty() ? 0 : column_start_.back(); }

 private:
  void SolveOnce(double* b) const;  // with the factors alone

  std::vector<int> order_, inverse_order_;
  std::vector<int> parent_;        // elimination tree
  std::vector<int> column_start_;  // of L, from the column counts
  std::vector<int> row_index_;
  std::vector<double> l_value_, pivot_;
  mutable std::vector<double> work_, residual_, correction_;
};

}  // namespace stsopt::linear_solver
