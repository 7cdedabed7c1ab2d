// Sparse LDL^T with 1x1 and 2x2 pivots fixed in the analysis (as MA57 with its matching
// option): the elimination order is a list of pivot groups of one or two rows, D holds a full
// symmetric block per group, and the factorization is up-looking on the elimination tree of
// the compressed graph, so it costs what a 1x1 factorization does per entry. A pair such as
// [[h, a], [a, -delta]] (a variable without Hessian diagonal and a constraint row it appears
// in) is stable as one block where either 1x1 pivot would be tiny. The inertia is exact by
// Sylvester's law (a 2x2 block with a negative determinant is one positive and one negative
// eigenvalue, otherwise both have the sign of its trace). A multiplier above the growth limit
// (the threshold test for u = 1 / limit fails) or a zero pivot stops it: the caller re-orders
// or pivots instead.
#pragma once

#include <limits>
#include <vector>

#include "linear_solver/amd_ordering.h"
#include "linear_solver/iterative_refinement.h"
#include "linear_solver/sparse_ldlt.h"
#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {

class BlockLdlt {
 public:
  // The symbolic factorization of `matrix`'s pattern for the groups in elimination order (each
  // row in exactly one group).
  void Analyse(const SymmetricMatrix& matrix, const std::vector<PivotGroup>& groups);
  // A 1x1 pivot below `pivot_tolerance` times its row's largest original entry, or a 2x2 one
  // whose determinant is below it times the product of its two rows', counts as zero
  // (`singular`); a multiplier above `growth_limit` stops with `unstable`.
  FactorResult Factor(const SymmetricMatrix& matrix, double pivot_tolerance,
                      double growth_limit = std::numeric_limits<double>::infinity());
  // Solves A x = b in place (b becomes x), refining against `matrix` (the one factored).
  SolveReport Solve(const SymmetricMatrix& matrix, double* b) const;

  int dimension() const { return static_cast<int>(row_at_.size()); }
  int two_by_two_pivots() const { return two_by_two_; }
  // Entries of L (a 2x2 group's column pair counted as two columns).
  long long factor_nonzeros() const;

 private:
  void SolveOnce(double* b) const;

  // Rows by position (the groups' rows in elimination order) and back.
  std::vector<int> row_at_, position_of_;
  // Group g covers positions [group_start_[g], group_start_[g + 1]); group_of_ by position.
  std::vector<int> group_start_, group_of_;
  std::vector<int> parent_;  // elimination tree of the groups
  int two_by_two_ = 0;
  // Column group g of L: positions l_position_[e] for e in [l_start_[g], l_start_[g + 1]), each
  // with the group's width of values at l_value_[2 e], l_value_[2 e + 1] (stride 2).
  std::vector<int> l_start_, l_position_;
  std::vector<double> l_value_;
  // D per group, [d b; b e] at pivot_[3 g .. 3 g + 2] (b, e zero for a 1x1 group), and its
  // inverse in the same layout.
  std::vector<double> pivot_, inverse_;
  mutable std::vector<double> work_, residual_, correction_;
};

}  // namespace stsopt::linear_solver
