#include "linear_solver/amd_ordering.h"

#include <suitesparse/amd.h>

#include <algorithm>
#include <cmath>
#include <numeric>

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

}  // namespace

std::vector<int> AmdOrdering(const SymmetricMatrix& matrix) {
  return Amd(matrix.dimension(), matrix.column_start(), matrix.row_index());
}

std::vector<int> MatchedAmdOrdering(const SymmetricMatrix& matrix, double tiny_diagonal) {
  const int n = matrix.dimension();
  const auto& start = matrix.column_start();
  const auto& rows = matrix.row_index();
  const auto& values = matrix.value();
  const auto& row_max = matrix.row_max();
  std::vector<double> diagonal(n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int p = start[j]; p < start[j + 1]; ++p)
      if (rows[p] == j) diagonal[j] = values[p];
  auto tiny = [&](int r) { return std::abs(diagonal[r]) <= tiny_diagonal * row_max[r]; };
  // Each tiny-diagonal row is matched, greedily, with the row of its largest entry among those
  // with a proper diagonal that are still free; a pair becomes one node of the graph.
  std::vector<int> group(n, -1), first(n, -1), second(n, -1);
  int groups = 0;
  for (int c = 0; c < n; ++c) {
    if (!tiny(c)) continue;
    int best = -1;
    double best_value = 0;
    for (int p = start[c]; p < start[c + 1]; ++p) {
      const int r = rows[p];
      if (r == c || tiny(r) || group[r] >= 0 || std::abs(values[p]) <= best_value) continue;
      best = r;
      best_value = std::abs(values[p]);
    }
    if (best < 0) continue;
    group[best] = group[c] = groups;
    first[groups] = best;  // the variable first: after it, the row's diagonal is nonzero
    second[groups] = c;
    ++groups;
  }
  for (int r = 0; r < n; ++r)
    if (group[r] < 0) {
      group[r] = groups;
      first[groups++] = r;
    }
  // The pattern of the compressed graph (both triangles, no duplicates).
  std::vector<std::vector<int>> adjacency(groups);
  for (int j = 0; j < n; ++j)
    for (int p = start[j]; p < start[j + 1]; ++p) adjacency[group[j]].push_back(group[rows[p]]);
  std::vector<int> column_start(groups + 1, 0), row_index;
  for (int g = 0; g < groups; ++g) {
    auto& a = adjacency[g];
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    row_index.insert(row_index.end(), a.begin(), a.end());
    column_start[g + 1] = static_cast<int>(row_index.size());
  }
  std::vector<int> order;
  order.reserve(n);
  for (int g : Amd(groups, column_start, row_index)) {
    order.push_back(first[g]);
    if (second[g] >= 0) order.push_back(second[g]);
  }
  return order;
}

}  // namespace stsopt::linear_solver
