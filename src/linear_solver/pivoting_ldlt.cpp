#include "linear_solver/pivoting_ldlt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <tuple>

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
  auto add = [out](int r, double v) {
    if (!out->in_pattern[r]) {
      out->in_pattern[r] = 1;
      out->pattern.push_back(r);
    }
    out->value[r] += v;
  };
  // A column computed before (a delayed one, or a 2x2 partner tried) starts from what it was
  // then and takes only the updates since: a delayed column costs its new updates per visit.
  ColumnCache& cache = cache_[column];
  size_t first_update = 0;
  if (cache.valid) {
    for (const auto& [r, v] : cache.entries)
      if (!eliminated_[r]) add(r, v);
    first_update = cache.updates_applied;
  } else {
    const auto& start = matrix.column_start();
    const auto& rows = matrix.row_index();
    const auto& values = matrix.value();
    for (int p = start[column]; p < start[column + 1]; ++p)
      if (!eliminated_[rows[p]]) add(rows[p], values[p]);
  }
  // Column k of A - sum_s L(:, s) (D L(k, :)^T)_s over the eliminated steps s with L(k, s) != 0
  // (both steps of a 2x2 block are appended together, so they are on the same side of
  // first_update).
  const auto& entries = row_entries_[column];
  for (size_t e = first_update; e < entries.size(); ++e)
    row_coefficient_[entries[e].first] = entries[e].second;
  for (size_t e = first_update; e < entries.size(); ++e) {
    const auto [s, l] = entries[e];
    double coefficient = diagonal_[s] * l;
    if (partner_step_[s] >= 0) coefficient += off_diagonal_[s] * row_coefficient_[partner_step_[s]];
    for (int p = l_start_[s]; p < l_start_[s + 1]; ++p)
      if (!eliminated_[l_row_[p]]) add(l_row_[p], -l_value_[p] * coefficient);
  }
  for (size_t e = first_update; e < entries.size(); ++e) row_coefficient_[entries[e].first] = 0.0;
}

void PivotingLdlt::SaveColumn(int column, const Column& computed) {
  // Only for a column that stays (delayed, or a partner not taken): most are eliminated at once.
  ColumnCache& cache = cache_[column];
  cache.valid = true;
  cache.updates_applied = row_entries_[column].size();
  cache.entries.clear();
  for (int r : computed.pattern) cache.entries.emplace_back(r, computed.value[r]);
}

void PivotingLdlt::AppendPivot(int column, double diagonal, double off_diagonal,
                               int partner_step) {
  sequence_.push_back(column);
  cache_[column].valid = false;
  diagonal_.push_back(diagonal);
  off_diagonal_.push_back(off_diagonal);
  partner_step_.push_back(partner_step);
  eliminated_[column] = 1;
}

bool PivotingLdlt::ComesBefore(int a, int b) const {
  return anchor_[a] != anchor_[b] ? anchor_[a] < anchor_[b] : visit_[a] < visit_[b];
}

PivotingLdlt::TwoByTwo PivotingLdlt::TryTwoByTwo(const SymmetricMatrix& matrix, int c, int t,
                                                 double zero_tolerance) {
  const auto& row_max = matrix.row_max();
  TwoByTwo candidate;
  candidate.partner = t;
  second_.Clear();
  ComputeColumn(matrix, t, &second_);
  SaveColumn(t, second_);  // kept if this pair is not taken
  candidate.d = first_.value[c];
  candidate.e = second_.value[t];
  candidate.b = first_.value[t];
  candidate.det = candidate.d * candidate.e - candidate.b * candidate.b;
  int unused = 0;
  const double max_c = PatternMax(first_.value, first_.pattern, c, t, &unused);
  const double max_t = PatternMax(second_.value, second_.pattern, c, t, &unused);
  // Nonzero against the block's entries, and the coupling against the rows' scale (after a
  // rank loss, the remaining columns are rounding noise of consistent relative size).
  const double d = candidate.d, e = candidate.e, b = candidate.b, det = candidate.det;
  candidate.nonzero = std::abs(det) > zero_tolerance * (std::abs(d * e) + b * b) &&
                      std::isfinite(det) &&
                      std::abs(b) > zero_tolerance * std::max(row_max[c], row_max[t]);
  candidate.growth = std::max(std::abs(e) * max_c + std::abs(b) * max_t,
                              std::abs(b) * max_c + std::abs(d) * max_t) /
                     std::abs(det);
  return candidate;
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
  cache_.resize(n);
  for (ColumnCache& cache : cache_) cache.valid = false;  // keeps the storage
  // Columns come up by (anchor, visit): first in the order given, a delayed column right after
  // its parent (the first column that will update it), so that it waits only as long as its
  // column cannot change and its fill stays in its own subtree.
  anchor_.assign(n, 0);
  visit_.assign(n, 0);
  for (int k = 0; k < n; ++k) anchor_[order_[k]] = k;
  std::vector<char> delayed(n, 0);
  using Entry = std::tuple<int, int, int>;  // anchor, visit, column
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for (int k = 0; k < n; ++k) queue.emplace(k, 0, order_[k]);
  int visit_counter = 0;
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
  while (!queue.empty()) {
    const auto [anchor, visit, c] = queue.top();
    queue.pop();
    // Stale: taken earlier as the partner of a 2x2 pivot, or queued again after a delay.
    if (eliminated_[c] || anchor != anchor_[c] || visit != visit_[c]) continue;
    first_.Clear();
    second_.Clear();
    ComputeColumn(matrix, c, &first_);
    const double d = first_.value[c];
    int unused = -1;
    const double column_max = PatternMax(first_.value, first_.pattern, c, -1, &unused);
    const bool d_nonzero = std::abs(d) > zero_tolerance * row_max[c] && std::isfinite(d);
    const double growth_1x1 = column_max == 0 ? 0.0 : column_max / std::abs(d);
    bool take_1x1 = d_nonzero && growth_1x1 * threshold <= 1.0;
    TwoByTwo pair;
    bool take_2x2 = false;
    // The next column that will change this one and has not failed itself (a delayed column
    // waits for an update as this one would).
    int fresh_parent = -1;
    for (int r : first_.pattern)
      if (r != c && !delayed[r] && (fresh_parent < 0 || ComesBefore(r, fresh_parent)))
        fresh_parent = r;
    std::vector<TwoByTwo> tried;
    if (!take_1x1) {
      // 2x2 partners near this column in the order: the delayed columns it is coupled with
      // (they wait at the same place) and the fresh parent, the strongest couplings first.
      candidates_.clear();
      for (int r : first_.pattern)
        if (r != c && (delayed[r] || r == fresh_parent)) candidates_.push_back(r);
      const int tries = std::min<int>(kMaxPartnerTries, static_cast<int>(candidates_.size()));
      std::partial_sort(candidates_.begin(), candidates_.begin() + tries, candidates_.end(),
                        [this](int x, int y) {
                          return std::abs(first_.value[x]) > std::abs(first_.value[y]);
                        });
      for (int k = 0; k < tries && !take_2x2; ++k) {
        tried.push_back(TryTwoByTwo(matrix, c, candidates_[k], zero_tolerance));
        take_2x2 = tried.back().nonzero && tried.back().growth * threshold <= 1.0;
      }
      if (take_2x2) pair = tried.back();
    }
    if (!take_1x1 && !take_2x2 && fresh_parent >= 0) {
      // Strictly later each time (the fresh parent has not come up yet), so this ends.
      if (!delayed[c]) ++statistics_.delayed_columns;
      delayed[c] = 1;
      ++statistics_.delayed_pivots;
      SaveColumn(c, first_);
      anchor_[c] = anchor_[fresh_parent];
      visit_[c] = ++visit_counter;
      queue.emplace(anchor_[c], visit_[c], c);
      continue;
    }
    if (!take_1x1 && !take_2x2) {
      // Only delayed columns are left to pair with: the most stable nonzero pivot.
      ++statistics_.forced_pivots;
      for (const TwoByTwo& candidate : tried)
        if (candidate.nonzero && (!pair.nonzero || candidate.growth < pair.growth))
          pair = candidate;
      if (pair.nonzero && (!d_nonzero || pair.growth < growth_1x1)) {
        take_2x2 = true;
        if (pair.partner != tried.back().partner)
          pair = TryTwoByTwo(matrix, c, pair.partner, zero_tolerance);  // second_ back to it
      } else {
        take_1x1 = d_nonzero;
      }
    }
    if (take_1x1) {
      store_column(c, -1, first_, first_, 1.0 / d, 0.0);
      AppendPivot(c, d, 0.0, -1);
      count_sign(d);
    } else if (take_2x2) {
      const int t = pair.partner;
      const double e = pair.e, b = pair.b, det = pair.det;
      const int s = static_cast<int>(sequence_.size());
      // [L(r, s) L(r, s+1)] = [w_c(r) w_t(r)] D^-1, D^-1 = [e -b; -b d] / det.
      store_column(c, t, first_, second_, e / det, -b / det);
      store_column(c, t, second_, first_, d / det, -b / det);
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
    } else {
      first_.Clear();
      second_.Clear();
      result.singular = true;
      result.rank = static_cast<int>(sequence_.size());
      return result;
    }
  }
  first_.Clear();
  second_.Clear();
  result.rank = n;
  return result;
}

std::vector<PivotGroup> PivotingLdlt::PivotSequence() const {
  std::vector<PivotGroup> groups;
  for (size_t s = 0; s < sequence_.size(); ++s) {
    if (partner_step_[s] < 0) {
      groups.push_back({sequence_[s], -1});
    } else if (partner_step_[s] == static_cast<int>(s) + 1) {
      groups.push_back({sequence_[s], sequence_[s + 1]});
      ++s;
    }
  }
  return groups;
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
