#include "linear_solver/sparse_ldlt.h"

#include <algorithm>
#include <cmath>

namespace stsopt::linear_solver {

void SparseLdlt::Analyse(const SymmetricMatrix& matrix, std::vector<int> order) {
  const int n = matrix.dimension();
  order_ = std::move(order);
  inverse_order_.assign(n, 0);
  for (int k = 0; k < n; ++k) inverse_order_[order_[k]] = k;
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  // Row k of L has a non-zero in column i for every i reached from an entry a_ik (i < k, in
  // elimination order) by climbing the elimination tree up to k.
  parent_.assign(n, -1);
  std::vector<int> count(n, 0), visited(n, -1);
  for (int k = 0; k < n; ++k) {
    visited[k] = k;
    const int column = order_[k];
    for (int p = start[column]; p < start[column + 1]; ++p) {
      for (int i = inverse_order_[rows[p]]; i < k && visited[i] != k; i = parent_[i]) {
        if (parent_[i] == -1) parent_[i] = k;
        ++count[i];
        visited[i] = k;
      }
    }
  }
  column_start_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) column_start_[i + 1] = column_start_[i] + count[i];
  row_index_.assign(column_start_[n], 0);
  l_value_.assign(column_start_[n], 0.0);
  pivot_.assign(n, 0.0);
  work_.assign(n, 0.0);
}

FactorResult SparseLdlt::Factor(const SymmetricMatrix& matrix, double pivot_tolerance,
                               double growth_limit) {
  const int n = matrix.dimension();
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  const auto& values = matrix.value();
  const auto& row_max = matrix.row_max();
  FactorResult result;
  std::vector<int> filled(n, 0), visited(n, -1), pattern(n);
  std::vector<double>& y = work_;
  std::fill(y.begin(), y.end(), 0.0);
  for (int k = 0; k < n; ++k) {
    // Scatter column k of the permuted upper triangle into y; collect the rows of L's row k
    // (the tree paths below k) in topological order at pattern[top..n).
    int top = n;
    visited[k] = k;
    const int column = order_[k];
    for (int p = start[column]; p < start[column + 1]; ++p) {
      int i = inverse_order_[rows[p]];
      if (i > k) continue;
      y[i] += values[p];
      int length = 0;
      for (; visited[i] != k; i = parent_[i]) {
        pattern[length++] = i;
        visited[i] = k;
      }
      while (length > 0) pattern[--top] = pattern[--length];
    }
    double d = y[k];
    y[k] = 0.0;
    for (; top < n; ++top) {
      const int i = pattern[top];
      const double yi = y[i];
      y[i] = 0.0;
      const int end = column_start_[i] + filled[i];
      for (int p = column_start_[i]; p < end; ++p) y[row_index_[p]] -= l_value_[p] * yi;
      const double l_ki = yi / pivot_[i];
      if (std::abs(l_ki) > growth_limit) {
        std::fill(y.begin(), y.end(), 0.0);
        result.unstable = true;
        result.rank = k;
        return result;
      }
      d -= l_ki * yi;
      row_index_[end] = k;
      l_value_[end] = l_ki;
      ++filled[i];
    }
    if (!(std::abs(d) > pivot_tolerance * row_max[column]) || !std::isfinite(d)) {
      std::fill(y.begin(), y.end(), 0.0);
      result.singular = true;
      result.rank = k;
      return result;
    }
    pivot_[k] = d;
    if (d < 0) ++result.negative_eigenvalues;
    else ++result.positive_eigenvalues;
  }
  result.rank = n;
  return result;
}

void SparseLdlt::SolveOnce(double* b) const {
  const int n = dimension();
  std::vector<double>& x = work_;
  for (int k = 0; k < n; ++k) x[k] = b[order_[k]];
  for (int j = 0; j < n; ++j) {
    const double xj = x[j];
    if (xj == 0.0) continue;
    for (int p = column_start_[j]; p < column_start_[j + 1]; ++p)
      x[row_index_[p]] -= l_value_[p] * xj;
  }
  for (int j = 0; j < n; ++j) x[j] /= pivot_[j];
  for (int j = n - 1; j >= 0; --j) {
    double xj = x[j];
    for (int p = column_start_[j]; p < column_start_[j + 1]; ++p)
      xj -= l_value_[p] * x[row_index_[p]];
    x[j] = xj;
  }
  for (int k = 0; k < n; ++k) b[order_[k]] = x[k];
}

SolveReport SparseLdlt::Solve(const SymmetricMatrix& matrix, double* b) const {
  return RefinedSolve(matrix, b, [this](double* v) { SolveOnce(v); }, &residual_, &correction_);
}

}  // namespace stsopt::linear_solver
