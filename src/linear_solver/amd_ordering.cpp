#include "linear_solver/amd_ordering.h"

#include <suitesparse/amd.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <tuple>

namespace stsopt::linear_solver {

namespace {

std::vector<int> Amd(int n, const std::vector<int>& column_start, const std::vector<int>& rows) {
  std::vector<int> order(n);
  double control[AMD_CONTROL], info[AMD_INFO];
  amd_defaults(control);
  const int status = amd_order(n, column_start.data(), rows.data(), order.data(), control, info);
  // AMD fails only for invalid input or out of memory; the natural order is still correct.
  if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED) std::iota(order.begin(), order.end(), 0);
  return order;
}

std::vector<double> Diagonal(const SymmetricMatrix& matrix) {
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  const auto& values = matrix.value();
  std::vector<double> diagonal(matrix.dimension(), 0.0);
  for (int j = 0; j < matrix.dimension(); ++j)
    for (int p = start[j]; p < start[j + 1]; ++p)
      if (rows[p] == j) diagonal[j] = values[p];
  return diagonal;
}

}  // namespace

std::vector<int> AmdOrdering(const SymmetricMatrix& matrix) {
  return Amd(matrix.dimension(), matrix.column_start(), matrix.row_index());
}

std::vector<PivotGroup> AmdOnGroups(const SymmetricMatrix& matrix,
                                    const std::vector<PivotGroup>& groups) {
  const int n = matrix.dimension();
  const int count = static_cast<int>(groups.size());
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  std::vector<int> group_of(n, -1);
  for (int g = 0; g < count; ++g)
    for (int row : groups[g])
      if (row >= 0) group_of[row] = g;
  // The pattern of the compressed graph (both triangles, no duplicates).
  std::vector<std::vector<int>> adjacency(count);
  for (int j = 0; j < n; ++j)
    for (int p = start[j]; p < start[j + 1]; ++p)
      adjacency[group_of[j]].push_back(group_of[rows[p]]);
  std::vector<int> column_start(count + 1, 0), row_index;
  for (int g = 0; g < count; ++g) {
    auto& a = adjacency[g];
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    row_index.insert(row_index.end(), a.begin(), a.end());
    column_start[g + 1] = static_cast<int>(row_index.size());
  }
  std::vector<PivotGroup> ordered;
  ordered.reserve(count);
  for (int g : Amd(count, column_start, row_index)) ordered.push_back(groups[g]);
  return ordered;
}

std::vector<int> Flatten(const std::vector<PivotGroup>& groups) {
  std::vector<int> order;
  for (const PivotGroup& group : groups)
    for (int row : group)
      if (row >= 0) order.push_back(row);
  return order;
}

std::vector<int> MatchedAmdOrdering(const SymmetricMatrix& matrix, double tiny_diagonal) {
  const int n = matrix.dimension();
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  const auto& values = matrix.value();
  const auto& row_max = matrix.row_max();
  std::vector<double> diagonal = Diagonal(matrix);
  auto tiny = [&](int r) { return std::abs(diagonal[r]) <= tiny_diagonal * row_max[r]; };
  // Each tiny-diagonal row is matched, greedily, with the row of its largest entry among those
  // with a proper diagonal that are still free; a pair becomes one node of the graph.
  std::vector<char> matched(n, 0);
  std::vector<PivotGroup> groups;
  for (int c = 0; c < n; ++c) {
    if (!tiny(c)) continue;
    int best = -1;
    double best_value = 0;
    for (int p = start[c]; p < start[c + 1]; ++p) {
      const int r = rows[p];
      if (r == c || tiny(r) || matched[r] || std::abs(values[p]) <= best_value) continue;
      best = r;
      best_value = std::abs(values[p]);
    }
    if (best < 0) continue;
    matched[best] = matched[c] = 1;
    groups.push_back({best, c});  // the variable first: after it, the row's diagonal is nonzero
  }
  for (int r = 0; r < n; ++r)
    if (!matched[r]) groups.push_back({r, -1});
  return Flatten(AmdOnGroups(matrix, groups));
}

std::vector<PivotGroup> PairedAmdOrdering(const SymmetricMatrix& matrix, double weak_diagonal) {
  const int n = matrix.dimension();
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  const auto& values = matrix.value();
  const auto& row_max = matrix.row_max();
  const std::vector<double> diagonal = Diagonal(matrix);
  auto weak = [&](int r) { return std::abs(diagonal[r]) <= weak_diagonal * row_max[r]; };
  // The largest off-diagonal entry of each row.
  std::vector<double> off_max(n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int p = start[j]; p < start[j + 1]; ++p)
      if (rows[p] != j) off_max[j] = std::max(off_max[j], std::abs(values[p]));
  // Candidate partners of a weak row c: the rows r it has an entry a in, scored by the
  // inverse of the growth bound of the block [[a_rr, a], [a, a_cc]]: its inverse is about
  // max(|a_rr|, |a|) / a^2, times the rows' other entries (a variable with a huge barrier term,
  // whose Schur complement a^2 / a_rr is tiny, scores low). Best first.
  std::vector<std::vector<std::pair<double, int>>> candidates(n);
  for (int c = 0; c < n; ++c) {
    if (!weak(c)) continue;
    for (int p = start[c]; p < start[c + 1]; ++p) {
      const int r = rows[p];
      const double a = std::abs(values[p]);
      if (r == c || a == 0.0) continue;
      const double inverse = std::max({std::abs(diagonal[r]), std::abs(diagonal[c]), a}) / (a * a);
      candidates[c].emplace_back(1.0 / (inverse * std::max({off_max[c], off_max[r], a})), r);
    }
    std::sort(candidates[c].begin(), candidates[c].end(), std::greater<>());
  }
  // A matching of weak rows (owners of a pair) to partners, as large as it gets on the good
  // candidates first (augmenting paths, Kuhn's algorithm), then on the weaker ones.
  std::vector<int> partner(n, -1), owner(n, -1), stamp(n, -1);
  int visit = 0;
  std::function<bool(int, double)> augment = [&](int w, double min_score) {
    for (const auto& [score, r] : candidates[w]) {
      if (score < min_score) break;
      if (owner[r] < 0 && partner[r] >= 0) continue;  // r owns a pair itself
      if (stamp[r] == visit) continue;
      stamp[r] = visit;
      if (owner[r] < 0 || augment(owner[r], min_score)) {
        owner[r] = w;
        partner[w] = r;
        return true;
      }
    }
    return false;
  };
  for (double min_score : {1e-2, 1e-4, 1e-6, 1e-8, 0.0})
    for (int w = 0; w < n; ++w)
      if (weak(w) && partner[w] < 0 && owner[w] < 0) {
        stamp[w] = ++visit;  // not a partner on its own path
        augment(w, min_score);
      }
  for (int r = 0; r < n; ++r)
    if (owner[r] >= 0) partner[r] = owner[r];
  std::vector<PivotGroup> groups;
  for (int r = 0; r < n; ++r) {
    if (partner[r] < 0) groups.push_back({r, -1});
    // The stronger diagonal first, for the pivoting factorization's flattened order.
    else if (r < partner[r]) groups.push_back(weak(r) ? PivotGroup{partner[r], r}
                                                      : PivotGroup{r, partner[r]});
  }
  return AmdOnGroups(matrix, groups);
}

}  // namespace stsopt::linear_solver
