#include "linear_solver/stage_interior.h"

#include <algorithm>
#include <cmath>

namespace stsopt::linear_solver {

std::pair<double, double> TwoByTwoEigenvalues(double a, double b, double c) {
  // sqrt where the squares cannot overflow (hypot costs several times as much).
  const double h = 0.5 * (a - c);
  const double radius = std::max(std::abs(h), std::abs(b)) < 1e150 ? std::sqrt(h * h + b * b)
                                                                   : std::hypot(h, b);
  const double mean = 0.5 * (a + c);
  const double big = mean + std::copysign(radius, mean);
  if (big == 0.0) return {0.0, 0.0};
  return {big, (a * c - b * b) / big};
}

void InteriorFactor::Clear() {
  pivots.clear();
  row.clear();
  l0.clear();
  l1.clear();
}

void InteriorFactor::Forward(double* z) const {
  for (const Pivot& p : pivots) {
    if (p.size == 1) {
      const double zk = z[p.rows[0]];
      for (int e = p.first; e < p.last; ++e) z[row[e]] -= l0[e] * zk;
      z[p.rows[0]] = zk * p.inverse[0];
    } else {
      const double zk = z[p.rows[0]], zj = z[p.rows[1]];
      for (int e = p.first; e < p.last; ++e) z[row[e]] -= l0[e] * zk + l1[e] * zj;
      z[p.rows[0]] = p.inverse[0] * zk + p.inverse[1] * zj;
      z[p.rows[1]] = p.inverse[1] * zk + p.inverse[2] * zj;
    }
  }
}

void InteriorFactor::Backward(double* z) const {
  for (auto p = pivots.rbegin(); p != pivots.rend(); ++p) {
    double sk = 0, sj = 0;
    for (int e = p->first; e < p->last; ++e) {
      const double x = z[row[e]];
      sk += l0[e] * x;
      if (p->size == 2) sj += l1[e] * x;
    }
    z[p->rows[0]] -= sk;
    if (p->size == 2) z[p->rows[1]] -= sj;
  }
}

InteriorResult CondenseInterior(double* block, int size, const int* position,
                                const std::vector<int>& order, const std::vector<char>& interior,
                                const std::vector<double>& scale, double threshold,
                                double tolerance, std::vector<char>* eliminated_rows,
                                InteriorFactor* factor) {
  InteriorResult result;
  std::vector<char>& eliminated = *eliminated_rows;
  auto column = [&](int j) { return block + static_cast<size_t>(j) * size; };
  // The rows not eliminated yet (in any order) and where each is in that list.
  std::vector<int> active, where(size, -1);
  for (int i = 0; i < size; ++i)
    if (!eliminated[i]) where[i] = active.size(), active.push_back(i);
  auto remove = [&](int i) {
    const int last = active.back();
    active[where[i]] = last;
    where[last] = where[i];
    active.pop_back();
    where[i] = -1;
  };
  // The nonzeros of column k among the rows not eliminated, k itself (and `skip`) left out.
  std::vector<int> nonzero, nonzero_j, rows;
  rows.reserve(size);
  std::vector<char> in_union(size, 0);
  std::vector<int> buffer(size);
  auto gather = [&](int k, int skip, std::vector<int>* list) {
    int* __restrict out = buffer.data();
    int count = 0;
    double largest = 0;
    const double* __restrict a = column(k);
    const int* __restrict rows_left = active.data();
    const int left = active.size();
    for (int t = 0; t < left; ++t) {
      const int i = rows_left[t];
      const double v = std::abs(a[i]);
      if (v == 0.0 || i == k || i == skip) continue;
      out[count++] = i;
      largest = std::max(largest, v);
    }
    list->assign(out, out + count);
    return largest;
  };
  for (int k : order) {
    if (eliminated[k]) continue;
    double* ak = column(k);
    const double d = ak[k];
    const double largest_k = gather(k, -1, &nonzero);
    if (std::abs(d) > threshold * largest_k && std::abs(d) > tolerance * scale[k]) {
      // 1x1: l_i = a_ik / d; A_ij -= l_i a_jk.
      InteriorFactor::Pivot pivot;
      pivot.size = 1;
      pivot.rows[0] = position[k];
      pivot.inverse[0] = 1.0 / d;
      pivot.first = factor->row.size();
      const int count = nonzero.size();
      for (int i : nonzero) {
        factor->row.push_back(position[i]);
        factor->l0.push_back(ak[i] / d);
        factor->l1.push_back(0.0);
      }
      const double* __restrict l = factor->l0.data() + pivot.first;
      const int* __restrict index = nonzero.data();
      for (int j : nonzero) {
        double* __restrict aj = column(j);
        const double ajk = ak[j];
        for (int e = 0; e < count; ++e) aj[index[e]] -= l[e] * ajk;
      }
      pivot.last = factor->row.size();
      factor->pivots.push_back(pivot);
      eliminated[k] = 1;
      remove(k);
      ++(d > 0 ? result.positive : result.negative);
      ++result.one_by_one;
      continue;
    }
    // 2x2 with the interior row of k's largest entry.
    int j = -1;
    double largest = 0;
    for (int i : nonzero)
      if (interior[i] && std::abs(ak[i]) > largest) largest = std::abs(ak[i]), j = i;
    if (j < 0) continue;
    double* aj = column(j);
    const double b = ak[j], e = aj[j];
    const double c_k = gather(k, j, &nonzero);
    const double c_j = gather(j, k, &nonzero_j);
    const auto [big, small] = TwoByTwoEigenvalues(d, b, e);
    const double det = d * e - b * b;
    const double row_scale = std::max(scale[k], scale[j]);
    if (!(std::abs(small) > tolerance * row_scale) ||
        (std::abs(e) * c_k + std::abs(b) * c_j) * threshold > std::abs(det) ||
        (std::abs(b) * c_k + std::abs(d) * c_j) * threshold > std::abs(det))
      continue;
    InteriorFactor::Pivot pivot;
    pivot.size = 2;
    pivot.rows[0] = position[k];
    pivot.rows[1] = position[j];
    pivot.inverse[0] = e / det;
    pivot.inverse[1] = -b / det;
    pivot.inverse[2] = d / det;
    pivot.first = factor->row.size();
    rows = nonzero;
    for (int i : rows) in_union[i] = 1;
    for (int i : nonzero_j)
      if (!in_union[i]) rows.push_back(i), in_union[i] = 1;
    for (int i : rows) {
      in_union[i] = 0;
      // [l0 l1] = [a_ik a_ij] D^-1.
      factor->row.push_back(position[i]);
      factor->l0.push_back(ak[i] * pivot.inverse[0] + aj[i] * pivot.inverse[1]);
      factor->l1.push_back(ak[i] * pivot.inverse[1] + aj[i] * pivot.inverse[2]);
    }
    const double* __restrict l0 = factor->l0.data() + pivot.first;
    const double* __restrict l1 = factor->l1.data() + pivot.first;
    const int* __restrict index = rows.data();
    const int count = rows.size();
    for (int c : rows) {
      double* __restrict ac = column(c);
      const double ack = ak[c], acj = aj[c];
      for (int r = 0; r < count; ++r) ac[index[r]] -= l0[r] * ack + l1[r] * acj;
    }
    pivot.last = factor->row.size();
    factor->pivots.push_back(pivot);
    eliminated[k] = eliminated[j] = 1;
    remove(k);
    remove(j);
    if (det < 0) {
      ++result.positive, ++result.negative;
    } else {
      result.positive += big > 0 ? 2 : 0;
      result.negative += big > 0 ? 0 : 2;
    }
    ++result.two_by_two;
  }
  for (int k : order) result.left += !eliminated[k];
  return result;
}

}  // namespace stsopt::linear_solver
