// Sparse LDL^T of a symmetric indefinite matrix with threshold pivoting: D is block diagonal
// with 1x1 and 2x2 blocks, so the inertia is exact by Sylvester's law (a 2x2 block with a
// negative determinant is one positive and one negative eigenvalue, otherwise both have the
// sign of its trace). Left-looking, in a fill-reducing order (AMD), on a pattern that grows as
// it goes (pivoting changes the fill, so there is no static symbolic phase). Pivots stay close
// to where the order puts them, as in a multifrontal code, so that the fill stays near the
// 1x1 factorization's:
// - a column whose diagonal passes the threshold test |d| >= u * max_i |l_i| is a 1x1 pivot;
// - otherwise it is paired with its parent (the first later column in its pattern, which
//   holds the column's pattern already) into a 2x2 pivot if that passes the same test (MA57's:
//   |D^-1| times the two columns' maxima <= 1/u);
// - otherwise it is delayed to just after its parent, the first column whose elimination
//   changes it; a column that comes up unchanged (or after kMaxDelays) takes the most stable
//   nonzero pivot, the 2x2 partner then also sought among all rows (the largest entry); if
//   none is nonzero the matrix is reported singular (so that IPOPT regularizes it, as with
//   MA27's INFO(1) = 3).
#pragma once

#include <utility>
#include <vector>

#include "linear_solver/amd_ordering.h"
#include "linear_solver/iterative_refinement.h"
#include "linear_solver/sparse_ldlt.h"
#include "linear_solver/symmetric_matrix.h"

namespace stsopt::linear_solver {

struct PivotingStatistics {
  int two_by_two_pivots = 0;
  int delayed_columns = 0;
  int delayed_pivots = 0;  // delays, counted each time
  int forced_pivots = 0;   // pivots taken although they failed the threshold test
};

class PivotingLdlt {
 public:
  void Analyse(const SymmetricMatrix& matrix, std::vector<int> order);
  // `threshold` is u above (0 < u <= 0.5); a pivot (or a 2x2 determinant) below
  // `zero_tolerance` relative to its entries counts as zero.
  FactorResult Factor(const SymmetricMatrix& matrix, double threshold, double zero_tolerance);
  // Solves A x = b in place (b becomes x), refining against `matrix` (the one factored); after
  // a singular factorization, b is left as it is and the residual reported as 1.
  SolveReport Solve(const SymmetricMatrix& matrix, double* b) const;

  int dimension() const { return static_cast<int>(order_.size()); }
  long long factor_nonzeros() const { return static_cast<long long>(l_row_.size()); }
  const PivotingStatistics& statistics() const { return statistics_; }
  // The pivots of the last complete factorization in the order taken (a 2x2 pivot as one
  // group, delays included): an order in which a fixed-pivot factorization of a nearby matrix
  // (IPOPT's next iterate) passes without pivoting.
  std::vector<PivotGroup> PivotSequence() const;

 private:
  // A column of the not-yet-eliminated part of A - L D L^T, dense in `value`, its rows listed.
  struct Column {
    std::vector<double> value;
    std::vector<char> in_pattern;
    std::vector<int> pattern;
    void Clear();
  };
  // A 2x2 pivot candidate (columns c and partner): [d b; b e], its determinant, its growth
  // (the largest entry of L it would make), and whether it is numerically nonzero.
  struct TwoByTwo {
    int partner = -1;
    double d = 0, e = 0, b = 0, det = 0, growth = 0;
    bool nonzero = false;
  };
  static constexpr int kMaxPartnerTries = 3;
  // A column of the not-yet-eliminated part as last computed, and how many of its row's
  // updates (row_entries_) it has taken.
  struct ColumnCache {
    bool valid = false;
    size_t updates_applied = 0;
    std::vector<std::pair<int, double>> entries;
  };

  void ComputeColumn(const SymmetricMatrix& matrix, int column, Column* out);
  void SaveColumn(int column, const Column& computed);  // into cache_
  // Column `c` is in first_; computes the partner's column into second_.
  TwoByTwo TryTwoByTwo(const SymmetricMatrix& matrix, int c, int partner, double zero_tolerance);
  bool ComesBefore(int a, int b) const;  // in the current processing order
  void AppendPivot(int column, double diagonal, double off_diagonal, int partner_step);
  void SolveOnce(double* b) const;

  std::vector<int> order_;
  // The factor, by elimination step s: column sequence_[s] of L (original row indices) in
  // l_row_ / l_value_ [l_start_[s], l_start_[s+1]); D's diagonal; for a 2x2 block (steps s and
  // s + 1), the off-diagonal and the partner's step (-1 for a 1x1 block).
  std::vector<int> sequence_, l_start_, l_row_, partner_step_;
  std::vector<double> l_value_, diagonal_, off_diagonal_;
  // Per original row r, the steps s with L(r, s) != 0 and that value (left-looking needs rows).
  std::vector<std::vector<std::pair<int, double>>> row_entries_;
  std::vector<char> eliminated_;
  // Processing order: by anchor (a position in order_), then by visit (0 first, then delays).
  std::vector<int> anchor_, visit_;
  std::vector<double> row_coefficient_;  // L(k, s) by step, scattered for one column k
  Column first_, second_;
  std::vector<int> candidates_;
  std::vector<ColumnCache> cache_;
  PivotingStatistics statistics_;
  mutable std::vector<double> work_, residual_, correction_;
};

}  // namespace stsopt::linear_solver
