#include "linear_solver/pivoting_ldlt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stsopt::linear_solver {
namespace {

// max |value[r]| over the pattern, rows `skip_a` and `skip_b` left out; its row in *where.
double PatternMax(const std::vector<double>& value, const std::vector<int>& pattern, int skip_a,
                  int skip_b, int* where) {
  double m = 0;
  *where = -1;
  for (int r : pattern) {
    if (r == skip_a || r == skip_b) continue;
    if (std::abs(value[r]) > m) {
      m = std::abs(value[r]);
      *where = r;
    }
  }
  return m;
}

}  // namespace

void PivotingLdlt::Column::Clear() {
  for (int r : pattern) {
    value[r] = 0.0;
    in_pattern[r] = 0;
  }
  pattern.clear();
}

void PivotingLdlt::Analyse(const SymmetricMatrix& matrix, std::vector<int> order) {
  const int n = matrix.dimension();
  order_ = std::move(order);
  for (Column* c : {&first_, &second_}) {
    c->value.assign(n, 0.0);
    c->in_pattern.assign(n, 0);
    c->pattern.clear();
  }
  row_entries_.assign(n, {});
  row_coefficient_.assign(n, 0.0);
  work_.assign(n, 0.0);
}

void PivotingLdlt::ComputeColumn(const SymmetricMatrix& matrix, int column, Column* out) {
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  const auto& values = matrix.value();
  auto add = [out](int r, double v) {
    if (!out->in_pattern[r]) {
      out->in_pattern[r] = 1;
      out->pattern.push_back(r);
    }
    out->value[r] += v;
  };
  for (int p = start[column]; p < start[column + 1]; ++p)
    if (!eliminated_[rows[p]]) add(rows[p], values[p]);
  // Column k of A - sum_s L(:, s) (D L(k, :)^T)_s over the eliminated steps s with L(k, s) != 0.
  const auto& entries = row_entries_[column];
  for (const auto& [s, l] : entries) row_coefficient_[s] = l;
  for (const auto& [s, l] : entries) {
    double coefficient = diagonal_[s] * l;
    if (partner_step_[s] >= 0) coefficient += off_diagonal_[s] * row_coefficient_[partner_step_[s]];
    for (int p = l_start_[s]; p < l_start_[s + 1]; ++p)
      if (!eliminated_[l_row_[p]]) add(l_row_[p], -l_value_[p] * coefficient);
  }
  for (const auto& entry : entries) row_coefficient_[entry.first] = 0.0;
}

void PivotingLdlt::AppendPivot(int column, double diagonal, double off_diagonal,
                               int partner_step) {
  sequence_.push_back(column);
  diagonal_.push_back(diagonal);
  off_diagonal_.push_back(off_diagonal);
  partner_step_.push_back(partner_step);
  eliminated_[column] = 1;
}

FactorResult PivotingLdlt::Factor(const SymmetricMatrix& matrix, double threshold,
                                  double zero_tolerance) {
  const int n = matrix.dimension();
  const auto& row_max = matrix.row_max();
  FactorResult result;
  statistics_ = PivotingStatistics();
  sequence_.clear();
  diagonal_.clear();
  off_diagonal_.clear();
  partner_step_.clear();
  l_start_.assign(1, 0);
  l_row_.clear();
  l_value_.clear();
  for (auto& entries : row_entries_) entries.clear();
  eliminated_.assign(n, 0);
  std::vector<int> queue = order_;
  std::vector<char> delayed(n, 0);
  auto count_sign = [&result](double eigenvalue_sign) {
    if (eigenvalue_sign < 0) ++result.negative_eigenvalues;
    else ++result.positive_eigenvalues;
  };
  auto store_column = [this](int row_skip_a, int row_skip_b, const Column& source,
                             const Column& other, double a, double b) {
    // L(r, s) = a * source(r) + b * other(r) over both patterns, rows of the pivot left out.
    const int s = static_cast<int>(l_start_.size()) - 1;
    const int passes = &other == &source ? 1 : 2;
    for (int pass = 0; pass < passes; ++pass) {
      const bool second_pass = pass == 1;
      for (int r : (second_pass ? other : source).pattern) {
        if (r == row_skip_a || r == row_skip_b) continue;
        if (second_pass && source.in_pattern[r]) continue;  // already stored from source
        const double l = a * source.value[r] + b * other.value[r];
        l_row_.push_back(r);
        l_value_.push_back(l);
        row_entries_[r].emplace_back(s, l);
      }
    }
    l_start_.push_back(static_cast<int>(l_row_.size()));
  };
  for (size_t q = 0; q < queue.size(); ++q) {
    const int c = queue[q];
    if (eliminated_[c]) continue;  // taken earlier as the partner of a 2x2 pivot
    ComputeColumn(matrix, c, &first_);
    const double d = first_.value[c];
    int t = -1;
    const double column_max = PatternMax(first_.value, first_.pattern, c, -1, &t);
    const bool d_nonzero = std::abs(d) > zero_tolerance * row_max[c] && std::isfinite(d);
    const double growth_1x1 = column_max == 0 ? 0.0 : column_max / std::abs(d);
    bool take_1x1 = d_nonzero && growth_1x1 * threshold <= 1.0;
    bool take_2x2 = false;
    double e = 0, b = 0, det = 0;
    if (!take_1x1 && t >= 0) {
      ComputeColumn(matrix, t, &second_);
      e = second_.value[t];
      b = first_.value[t];
      det = d * e - b * b;
      int unused = 0;
      const double max_c = PatternMax(first_.value, first_.pattern, c, t, &unused);
      const double max_t = PatternMax(second_.value, second_.pattern, c, t, &unused);
      // Nonzero against the block's entries, and the coupling against the rows' scale (after
      // a rank loss, the remaining columns are rounding noise of consistent relative size).
      const bool det_nonzero =
          std::abs(det) > zero_tolerance * (std::abs(d * e) + b * b) && std::isfinite(det) &&
          std::abs(b) > zero_tolerance * std::max(row_max[c], row_max[t]);
      const double growth_2x2 =
          std::max(std::abs(e) * max_c + std::abs(b) * max_t,
                   std::abs(b) * max_c + std::abs(d) * max_t) / std::abs(det);
      take_2x2 = det_nonzero && growth_2x2 * threshold <= 1.0;
      if (!take_2x2 && delayed[c]) {
        // Second time round: no more delays, the more stable of the two if either is nonzero.
        if (det_nonzero && (!d_nonzero || growth_2x2 < growth_1x1)) take_2x2 = true;
        else take_1x1 = d_nonzero;
      }
    } else if (!take_1x1 && delayed[c]) {
      take_1x1 = d_nonzero;
    }
    if (take_1x1) {
      store_column(c, -1, first_, first_, 1.0 / d, 0.0);
      AppendPivot(c, d, 0.0, -1);
      count_sign(d);
    } else if (take_2x2) {
      const int s = static_cast<int>(sequence_.size());
      // [L(r, s) L(r, s+1)] = [w_c(r) w_t(r)] D^-1, D^-1 = [e -b; -b d] / det.
      store_column(c, t, first_, second_, e / det, -b / det);
      store_column(c, t, second_, first_, d / det, -b / det);
      // The second column's pattern came first from `second_`; both hold the union of rows.
      AppendPivot(c, d, b, s + 1);
      AppendPivot(t, e, b, s);
      ++statistics_.two_by_two_pivots;
      if (det < 0) {
        count_sign(1);
        count_sign(-1);
      } else {
        count_sign(d + e);
        count_sign(d + e);
      }
    } else if (!delayed[c]) {
      delayed[c] = 1;
      ++statistics_.delayed_pivots;
      queue.push_back(c);
    } else {
      first_.Clear();
      second_.Clear();
      result.singular = true;
      result.rank = static_cast<int>(sequence_.size());
      return result;
    }
    first_.Clear();
    second_.Clear();
  }
  result.rank = n;
  return result;
}

void PivotingLdlt::SolveOnce(double* b) const {
  const int n = dimension();
  // L y = b; within a 2x2 block L(t, s) = 0, so steps in order work for both kinds.
  for (int s = 0; s < n; ++s) {
    const double x = b[sequence_[s]];
    if (x == 0.0) continue;
    for (int p = l_start_[s]; p < l_start_[s + 1]; ++p) b[l_row_[p]] -= l_value_[p] * x;
  }
  for (int s = 0; s < n; ++s) {
    if (partner_step_[s] < 0) {
      b[sequence_[s]] /= diagonal_[s];
    } else if (partner_step_[s] == s + 1) {
      const double d = diagonal_[s], e = diagonal_[s + 1], off = off_diagonal_[s];
      const double det = d * e - off * off;
      const double y1 = b[sequence_[s]], y2 = b[sequence_[s + 1]];
      b[sequence_[s]] = (e * y1 - off * y2) / det;
      b[sequence_[s + 1]] = (d * y2 - off * y1) / det;
    }
  }
  for (int s = n - 1; s >= 0; --s) {
    double x = b[sequence_[s]];
    for (int p = l_start_[s]; p < l_start_[s + 1]; ++p) x -= l_value_[p] * b[l_row_[p]];
    b[sequence_[s]] = x;
  }
}

SolveReport PivotingLdlt::Solve(const SymmetricMatrix& matrix, double* b) const {
  if (static_cast<int>(sequence_.size()) != dimension()) return SolveReport{0, 1.0};  // singular
  return RefinedSolve(matrix, b, [this](double* v) { SolveOnce(v); }, &residual_, &correction_);
}

}  // namespace stsopt::linear_solver
