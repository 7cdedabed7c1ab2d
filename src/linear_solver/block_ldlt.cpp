#include "linear_solver/block_ldlt.h"

#include <algorithm>
#include <cmath>

namespace stsopt::linear_solver {

void BlockLdlt::Analyse(const SymmetricMatrix& matrix, const std::vector<PivotGroup>& groups) {
  const int n = matrix.dimension();
  const int group_count = static_cast<int>(groups.size());
  row_at_.clear();
  group_start_.assign(1, 0);
  group_of_.clear();
  two_by_two_ = 0;
  for (int g = 0; g < group_count; ++g) {
    for (int row : groups[g])
      if (row >= 0) {
        row_at_.push_back(row);
        group_of_.push_back(g);
      }
    group_start_.push_back(static_cast<int>(row_at_.size()));
    if (groups[g][1] >= 0) ++two_by_two_;
  }
  position_of_.assign(n, 0);
  for (int p = 0; p < n; ++p) position_of_[row_at_[p]] = p;
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  // Block row k of L has a block in column group i for every i reached from an entry of k's
  // rows in group i < k by climbing the groups' elimination tree up to k; it holds k's width
  // of positions.
  parent_.assign(group_count, -1);
  std::vector<int> count(group_count, 0), visited(group_count, -1);
  for (int k = 0; k < group_count; ++k) {
    visited[k] = k;
    const int width = group_start_[k + 1] - group_start_[k];
    for (int q = group_start_[k]; q < group_start_[k + 1]; ++q) {
      const int row = row_at_[q];
      for (int p = start[row]; p < start[row + 1]; ++p) {
        for (int i = group_of_[position_of_[rows[p]]]; i < k && visited[i] != k;
             i = parent_[i]) {
          if (parent_[i] == -1) parent_[i] = k;
          count[i] += width;
          visited[i] = k;
        }
      }
    }
  }
  l_start_.assign(group_count + 1, 0);
  for (int g = 0; g < group_count; ++g) l_start_[g + 1] = l_start_[g] + count[g];
  l_position_.assign(l_start_[group_count], 0);
  l_value_.assign(2 * static_cast<size_t>(l_start_[group_count]), 0.0);
  pivot_.assign(3 * static_cast<size_t>(group_count), 0.0);
  inverse_.assign(3 * static_cast<size_t>(group_count), 0.0);
  work_.assign(2 * static_cast<size_t>(n), 0.0);
}

long long BlockLdlt::factor_nonzeros() const {
  long long total = 0;
  for (size_t g = 0; g + 1 < group_start_.size(); ++g)
    total += static_cast<long long>(l_start_[g + 1] - l_start_[g]) *
             (group_start_[g + 1] - group_start_[g]);
  return total;
}

FactorResult BlockLdlt::Factor(const SymmetricMatrix& matrix, double pivot_tolerance,
                               double growth_limit) {
  const int n = matrix.dimension();
  const int group_count = static_cast<int>(group_start_.size()) - 1;
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  const auto& values = matrix.value();
  const auto& row_max = matrix.row_max();
  FactorResult result;
  std::vector<int> filled(group_count, 0), visited(group_count, -1), pattern(group_count);
  // y holds, by position, the two columns of the current block row (stride 2).
  std::vector<double>& y = work_;
  std::fill(y.begin(), y.end(), 0.0);
  auto stop = [&](bool unstable, int k) {
    std::fill(y.begin(), y.end(), 0.0);
    result.unstable = unstable;
    result.singular = !unstable;
    result.rank = group_start_[k];
    return result;
  };
  for (int k = 0; k < group_count; ++k) {
    const int k0 = group_start_[k], width = group_start_[k + 1] - k0;
    // Scatter the block column of the permuted upper triangle; collect the column groups of
    // block row k (the tree paths below k) in topological order at pattern[top..).
    int top = group_count;
    visited[k] = k;
    for (int c = 0; c < width; ++c) {
      const int row = row_at_[k0 + c];
      for (int p = start[row]; p < start[row + 1]; ++p) {
        const int position = position_of_[rows[p]];
        int i = group_of_[position];
        if (i > k) continue;
        y[2 * position + c] += values[p];
        int length = 0;
        for (; visited[i] != k; i = parent_[i]) {
          pattern[length++] = i;
          visited[i] = k;
        }
        while (length > 0) pattern[--top] = pattern[--length];
      }
    }
    // D_k = [d b; b e], from A and then the updates.
    double d = y[2 * k0], b = 0, e = 0;
    y[2 * k0] = 0;
    if (width == 2) {
      b = y[2 * k0 + 1];
      e = y[2 * k0 + 3];
      y[2 * k0 + 1] = y[2 * k0 + 2] = y[2 * k0 + 3] = 0;
    }
    for (; top < group_count; ++top) {
      const int i = pattern[top];
      const int i0 = group_start_[i];
      const bool pair = group_start_[i + 1] - i0 == 2;
      // W = (L D)(k, i)^T, rows i's positions, columns k's rows.
      double w00 = y[2 * i0], w01 = y[2 * i0 + 1], w10 = 0, w11 = 0;
      y[2 * i0] = y[2 * i0 + 1] = 0;
      if (pair) {
        w10 = y[2 * i0 + 2];
        w11 = y[2 * i0 + 3];
        y[2 * i0 + 2] = y[2 * i0 + 3] = 0;
      }
      const int begin = l_start_[i], end = begin + filled[i];
      for (int q = begin; q < end; ++q) {
        const double l0 = l_value_[2 * q], l1 = l_value_[2 * q + 1];
        double* target = &y[2 * l_position_[q]];
        target[0] -= l0 * w00 + l1 * w10;
        target[1] -= l0 * w01 + l1 * w11;
      }
      // L(k, i) = W^T D_i^-1.
      const double* inv = &inverse_[3 * i];
      const double l00 = w00 * inv[0] + w10 * inv[1], l01 = w00 * inv[1] + w10 * inv[2];
      const double l10 = w01 * inv[0] + w11 * inv[1], l11 = w01 * inv[1] + w11 * inv[2];
      if (std::max({std::abs(l00), std::abs(l01), std::abs(l10), std::abs(l11)}) >
          growth_limit)
        return stop(true, k);
      d -= l00 * w00 + l01 * w10;
      b -= l00 * w01 + l01 * w11;
      e -= l10 * w01 + l11 * w11;
      l_position_[end] = k0;
      l_value_[2 * end] = l00;
      l_value_[2 * end + 1] = l01;
      if (width == 2) {
        l_position_[end + 1] = k0 + 1;
        l_value_[2 * end + 2] = l10;
        l_value_[2 * end + 3] = l11;
      }
      filled[i] += width;
    }
    double* piv = &pivot_[3 * k];
    double* inv = &inverse_[3 * k];
    if (width == 1) {
      if (!(std::abs(d) > pivot_tolerance * row_max[row_at_[k0]]) || !std::isfinite(d))
        return stop(false, k);
      piv[0] = d;
      inv[0] = 1.0 / d;
      if (d < 0) ++result.negative_eigenvalues;
      else ++result.positive_eigenvalues;
      continue;
    }
    // Nonzero against the rows' scales, as the two 1x1 pivots of a stable order would be
    // tested (|det| is their product).
    const double det = d * e - b * b;
    const double scale = row_max[row_at_[k0]] * row_max[row_at_[k0 + 1]];
    if (!(std::abs(det) > pivot_tolerance * scale) || !std::isfinite(det)) return stop(false, k);
    piv[0] = d;
    piv[1] = b;
    piv[2] = e;
    inv[0] = e / det;
    inv[1] = -b / det;
    inv[2] = d / det;
    if (det < 0) {
      ++result.negative_eigenvalues;
      ++result.positive_eigenvalues;
    } else if (d + e < 0) {
      result.negative_eigenvalues += 2;
    } else {
      result.positive_eigenvalues += 2;
    }
  }
  result.rank = n;
  return result;
}

void BlockLdlt::SolveOnce(double* b) const {
  const int n = dimension();
  const int group_count = static_cast<int>(group_start_.size()) - 1;
  std::vector<double>& x = work_;  // the first n of its 2 n
  for (int p = 0; p < n; ++p) x[p] = b[row_at_[p]];
  for (int g = 0; g < group_count; ++g) {
    const int g0 = group_start_[g];
    const double x0 = x[g0];
    const double x1 = group_start_[g + 1] - g0 == 2 ? x[g0 + 1] : 0.0;
    if (x0 == 0.0 && x1 == 0.0) continue;
    for (int q = l_start_[g]; q < l_start_[g + 1]; ++q)
      x[l_position_[q]] -= l_value_[2 * q] * x0 + l_value_[2 * q + 1] * x1;
  }
  for (int g = 0; g < group_count; ++g) {
    const int g0 = group_start_[g];
    const double* inv = &inverse_[3 * g];
    if (group_start_[g + 1] - g0 == 1) {
      x[g0] *= inv[0];
    } else {
      const double x0 = x[g0], x1 = x[g0 + 1];
      x[g0] = inv[0] * x0 + inv[1] * x1;
      x[g0 + 1] = inv[1] * x0 + inv[2] * x1;
    }
  }
  for (int g = group_count - 1; g >= 0; --g) {
    const int g0 = group_start_[g];
    double x0 = x[g0], x1 = 0;
    for (int q = l_start_[g]; q < l_start_[g + 1]; ++q) {
      const double xq = x[l_position_[q]];
      x0 -= l_value_[2 * q] * xq;
      x1 -= l_value_[2 * q + 1] * xq;
    }
    x[g0] = x0;
    if (group_start_[g + 1] - g0 == 2) x[g0 + 1] += x1;
  }
  for (int p = 0; p < n; ++p) b[row_at_[p]] = x[p];
}

SolveReport BlockLdlt::Solve(const SymmetricMatrix& matrix, double* b) const {
  return RefinedSolve(matrix, b, [this](double* v) { SolveOnce(v); }, &residual_, &correction_);
}

}  // namespace stsopt::linear_solver
