#include "linear_solver/stage_ldlt.h"

#include <Eigen/Dense>
#include <lapacke.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>

namespace stsopt::linear_solver {

static_assert(std::is_same<lapack_int, int>::value, "StageLdlt keeps LAPACK's pivots as int");

namespace {

using MatrixMap = Eigen::Map<Eigen::MatrixXd>;
using ConstMatrixMap = Eigen::Map<const Eigen::MatrixXd>;

// Inertia of one BK factorization's D and how many of its eigenvalues count as zero against
// `scale` (by the block's local row).
struct BlockInertia {
  int positive = 0, negative = 0, zero = 0;
  std::vector<int> zero_rows, weak_rows;  // local rows of the zero and the weak D blocks
};

// A D block is zero with an eigenvalue at most `tolerance` times its rows' scale, weak with
// one at most `weak` times it.
BlockInertia InertiaOfD(int n, const double* factor, const int* pivots,
                        const std::vector<double>& scale, double tolerance, double weak) {
  BlockInertia inertia;
  // The block's local row that each D position pivots on (LAPACK's interchanges in order).
  std::vector<int> row(n);
  std::iota(row.begin(), row.end(), 0);
  bool zero = false, is_weak = false;
  auto count = [&](double eigenvalue, double row_scale) {
    if (std::abs(eigenvalue) <= tolerance * row_scale)
      zero = true, ++inertia.zero;
    else if (eigenvalue > 0)
      ++inertia.positive;
    else
      ++inertia.negative;
    is_weak = is_weak || std::abs(eigenvalue) <= weak * row_scale;
  };
  auto classify = [&](int first, int count_rows) {
    for (int r = first; r < first + count_rows; ++r) {
      if (zero) inertia.zero_rows.push_back(row[r]);
      if (is_weak) inertia.weak_rows.push_back(row[r]);
    }
    zero = is_weak = false;
  };
  for (int k = 0; k < n;) {
    if (pivots[k] > 0) {
      std::swap(row[k], row[pivots[k] - 1]);
      count(factor[k + static_cast<size_t>(k) * n], scale[row[k]]);
      classify(k, 1);
      ++k;
    } else {
      std::swap(row[k + 1], row[-pivots[k] - 1]);
      const double a = factor[k + static_cast<size_t>(k) * n];
      const double b = factor[k + 1 + static_cast<size_t>(k) * n];
      const double c = factor[k + 1 + static_cast<size_t>(k + 1) * n];
      const double row_scale = std::max(scale[row[k]], scale[row[k + 1]]);
      const auto [first, second] = TwoByTwoEigenvalues(a, b, c);
      count(first, row_scale);
      count(second, row_scale);
      classify(k, 2);
      k += 2;
    }
  }
  return inertia;
}

}  // namespace

StagePartition StagesInMatrixOrder(std::vector<int> stage_begin) {
  StagePartition partition;
  const int n = stage_begin.empty() ? 0 : stage_begin.back();
  partition.row_at.resize(n);
  std::iota(partition.row_at.begin(), partition.row_at.end(), 0);
  partition.stage_begin = std::move(stage_begin);
  return partition;
}

bool StageLdlt::Analyse(const SymmetricMatrix& matrix, StagePartition partition,
                        std::string* error) {
  const int n = matrix.dimension();
  groups_.clear();
  singular_ = false;
  if (static_cast<int>(partition.row_at.size()) != n) {
    *error = "the stage order lists " + std::to_string(partition.row_at.size()) +
             " rows, the matrix has " + std::to_string(n);
    return false;
  }
  const std::vector<int>& begin = partition.stage_begin;
  if (begin.size() < 2 || begin.front() != 0 || begin.back() != n ||
      !std::is_sorted(begin.begin(), begin.end())) {
    *error = "stage_begin must rise from 0 to the dimension " + std::to_string(n);
    return false;
  }
  position_of_.assign(n, -1);
  for (int p = 0; p < n; ++p) {
    const int row = partition.row_at[p];
    if (row < 0 || row >= n || position_of_[row] >= 0) {
      *error = "the stage order must list every row once (row " + std::to_string(row) + ")";
      return false;
    }
    position_of_[row] = p;
  }
  // Empty stages dropped, so that neighbours in the list are neighbours in the matrix.
  partition.stage_begin.erase(std::unique(partition.stage_begin.begin(),
                                          partition.stage_begin.end()),
                              partition.stage_begin.end());
  partition_ = std::move(partition);
  const int stages = partition_.num_stages();
  stage_of_position_.resize(n);
  for (int s = 0; s < stages; ++s)
    std::fill(stage_of_position_.begin() + partition_.stage_begin[s],
              stage_of_position_.begin() + partition_.stage_begin[s + 1], s);
  coupled_rows_.assign(stages, {});
  const std::vector<int>& start = matrix.column_start();
  const std::vector<int>& row_index = matrix.row_index();
  for (int p = 0; p < n; ++p) {
    const int stage = stage_of_position_[p], column = partition_.row_at[p];
    bool coupled = false;
    for (int k = start[column]; k < start[column + 1]; ++k) {
      const int other = stage_of_position_[position_of_[row_index[k]]];
      if (std::abs(other - stage) > 1) {
        *error = "entry (" + std::to_string(row_index[k] + 1) + ", " +
                 std::to_string(column + 1) + ") couples stages " + std::to_string(other) +
                 " and " + std::to_string(stage) + ", which are not neighbours";
        return false;
      }
      coupled = coupled || other == stage - 1;
    }
    if (coupled) coupled_rows_[stage].push_back(p);
  }
  // Leaves: rows with one off-diagonal entry, to a row of their stage that is not a leaf too.
  leaf_partner_.assign(n, -1);
  leaf_diagonal_slot_.assign(n, -1);
  leaf_entry_slot_.assign(n, -1);
  for (int p = 0; p < n; ++p) {
    const int column = partition_.row_at[p];
    int off_diagonal = 0;
    for (int k = start[column]; k < start[column + 1]; ++k) {
      if (row_index[k] == column) {
        leaf_diagonal_slot_[p] = k;
      } else {
        ++off_diagonal;
        leaf_entry_slot_[p] = k;
      }
    }
    if (off_diagonal != 1) continue;
    const int partner = position_of_[row_index[leaf_entry_slot_[p]]];
    if (stage_of_position_[partner] == stage_of_position_[p]) leaf_partner_[p] = partner;
  }
  for (int p = 0; p < n; ++p) {
    const int partner = leaf_partner_[p];
    if (partner >= 0 && leaf_partner_[partner] == p) leaf_partner_[p] = leaf_partner_[partner] = -2;
  }
  for (int& partner : leaf_partner_) partner = std::max(partner, -1);
  OrderInteriors(matrix);
  return true;
}

void StageLdlt::OrderInteriors(const SymmetricMatrix& matrix) {
  const std::vector<int>& start = matrix.column_start();
  const std::vector<int>& row_index = matrix.row_index();
  const int stages = partition_.num_stages();
  interior_order_.assign(stages, {});
  std::vector<char> adjacent;
  for (int s = 0; s < stages; ++s) {
    // The graph of the stage's block: its rows, then the next stage's rows coupled to it (the
    // border, never eliminated here).
    const int first = partition_.stage_begin[s], own = partition_.stage_begin[s + 1] - first;
    std::vector<int> nodes(own);
    std::iota(nodes.begin(), nodes.end(), first);
    if (s + 1 < stages)
      nodes.insert(nodes.end(), coupled_rows_[s + 1].begin(), coupled_rows_[s + 1].end());
    const int size = nodes.size();
    std::unordered_map<int, int> local_of;
    for (int i = 0; i < size; ++i) local_of[nodes[i]] = i;
    adjacent.assign(static_cast<size_t>(size) * size, 0);
    auto edge = [&](int i, int j) -> char& { return adjacent[i + static_cast<size_t>(j) * size]; };
    for (int i = 0; i < own; ++i) {
      const int column = partition_.row_at[nodes[i]];
      for (int k = start[column]; k < start[column + 1]; ++k) {
        const auto j = local_of.find(position_of_[row_index[k]]);
        if (j != local_of.end() && j->second != i) edge(i, j->second) = edge(j->second, i) = 1;
      }
    }
    // The rows coupled to the stage before take a dense update from it.
    for (int a : coupled_rows_[s])
      for (int b : coupled_rows_[s])
        if (a != b) edge(local_of[a], local_of[b]) = 1;
    std::vector<int>& order = interior_order_[s];
    std::vector<char> gone(size, 0);
    // Leaves first (where one fails its own test it is tried here, paired with its partner);
    // they leave the graph (eliminating one fills nothing).
    for (int i = 0; i < own; ++i)
      if (leaf_partner_[first + i] >= 0) order.push_back(first + i), gone[i] = 1;
    // Then minimum degree.
    for (;;) {
      int best = -1, best_degree = 0;
      for (int i = 0; i < own; ++i) {
        if (gone[i]) continue;
        int d = 0;
        for (int j = 0; j < size; ++j) d += edge(i, j) && !gone[j];
        if (best < 0 || d < best_degree) best = i, best_degree = d;
      }
      if (best < 0) break;
      order.push_back(first + best);
      gone[best] = 1;
      for (int i = 0; i < size; ++i) {
        if (gone[i] || !edge(best, i)) continue;
        for (int j = 0; j < size; ++j)
          if (j != i && !gone[j] && edge(best, j)) edge(i, j) = 1;
      }
    }
  }
}

StageFactorResult StageLdlt::Factor(const SymmetricMatrix& matrix,
                                    const StageFactorOptions& options) {
  StageFactorResult result;
  groups_.resize(partition_.num_stages());  // reused: their vectors keep their memory
  singular_ = false;
  const int n = dimension(), stages = partition_.num_stages();
  const std::vector<int>& stage_begin = partition_.stage_begin;
  const std::vector<int>& start = matrix.column_start();
  const std::vector<int>& row_index = matrix.row_index();
  const std::vector<double>& value = matrix.value();
  const std::vector<double>& row_max = matrix.row_max();
  // What a stage leaves to the next: the Schur complement (dense) of its block on the rows it
  // delays and the next stage's rows coupled to it (`base_rows`, positions, the delayed first),
  // and how many stages each delayed row has been delayed through.
  std::vector<int> delayed, delays, base_rows;
  std::vector<double> base;
  std::vector<int> local_of(n, -1);
  std::vector<int> block_rows, block_delays, eliminated, next_delayed, next_delays, carried;
  std::vector<double> block, scale, factor, coupling, solved, product, next_base;
  std::vector<int> sparse_order;
  std::vector<char> may_pair, condensed, delay_out;
  std::vector<double> eliminated_scale;
  // Leaves whose diagonal passes the threshold test against their one entry are eliminated
  // first: a 1x1 pivot that only updates its partner's diagonal.
  leaves_.clear();
  std::vector<char> is_leaf(n, 0);
  for (int p = 0; p < n; ++p) {
    if (leaf_partner_[p] < 0) continue;
    const double d = leaf_diagonal_slot_[p] >= 0 ? value[leaf_diagonal_slot_[p]] : 0.0;
    const double a = value[leaf_entry_slot_[p]];
    const double row = row_max[partition_.row_at[p]];
    const double threshold = options.leaf_threshold * std::abs(a);
    if (std::abs(d) <= std::max(options.pivot_tolerance * row, threshold)) continue;
    leaves_.push_back({p, leaf_partner_[p], d, a});
    is_leaf[p] = 1;
    ++(d > 0 ? result.factor.positive_eigenvalues : result.factor.negative_eigenvalues);
    ++result.factor.rank;
  }
  result.leaf_pivots = static_cast<int>(leaves_.size());
  size_t next_leaf = 0;
  for (int s = 0; s < stages; ++s) {
    const bool last = s + 1 == stages;
    // The block: the delayed rows, the stage's own, then the border (the next stage's rows
    // coupled to this one, which only collect this block's Schur complement); full symmetric,
    // column-major.
    block_rows = delayed;
    block_delays = delays;
    for (int p = stage_begin[s]; p < stage_begin[s + 1]; ++p) {
      if (is_leaf[p]) continue;
      block_rows.push_back(p);
      block_delays.push_back(0);
    }
    const int carried_in = delayed.size(), own_end = block_rows.size();
    if (!last) block_rows.insert(block_rows.end(), coupled_rows_[s + 1].begin(),
                                 coupled_rows_[s + 1].end());
    const int size = static_cast<int>(block_rows.size());
    for (int i = 0; i < size; ++i) local_of[block_rows[i]] = i;
    block.assign(static_cast<size_t>(size) * size, 0.0);
    auto at = [&](int i, int j) -> double& { return block[i + static_cast<size_t>(j) * size]; };
    // The stage's own entries (with the border's); the delayed rows' come with the base.
    for (int q = carried_in; q < own_end; ++q) {
      const int column = partition_.row_at[block_rows[q]];
      for (int k = start[column]; k < start[column + 1]; ++k) {
        const int p = local_of[position_of_[row_index[k]]];
        if (p >= carried_in) at(p, q) = at(q, p) = value[k];
      }
    }
    const int base_size = base_rows.size();
    for (int j = 0; j < base_size; ++j)
      for (int i = 0; i < base_size; ++i)
        at(local_of[base_rows[i]], local_of[base_rows[j]]) +=
            base[i + static_cast<size_t>(j) * base_size];
    for (; next_leaf < leaves_.size() && leaves_[next_leaf].row < stage_begin[s + 1]; ++next_leaf) {
      const Leaf& leaf = leaves_[next_leaf];
      at(local_of[leaf.partner], local_of[leaf.partner]) -= leaf.entry * leaf.entry / leaf.pivot;
    }
    // A pivot's scale: its row's largest original entry.
    scale.assign(size, 0.0);
    for (int q = 0; q < size; ++q) scale[q] = row_max[partition_.row_at[block_rows[q]]];
    Group& group = groups_[s];
    group.interior.Clear();
    // Sparse first: the stage's rows in the fixed order, each pivot where it passes the
    // threshold test; the rows whose pivots fail are factored densely below, with those
    // delayed in.
    condensed.assign(size, 0);
    if (options.condense_interior) {
      may_pair.assign(size, 0);
      std::fill(may_pair.begin() + carried_in, may_pair.begin() + own_end, 1);
      if (options.dense_interface)
        for (int p : coupled_rows_[s]) may_pair[local_of[p]] = 0;
      sparse_order.clear();
      for (int p : interior_order_[s])
        if (local_of[p] >= 0 && may_pair[local_of[p]]) sparse_order.push_back(local_of[p]);
      const InteriorResult sparse = CondenseInterior(
          block.data(), size, block_rows.data(), sparse_order, may_pair, scale,
          options.interior_threshold, options.pivot_tolerance, &condensed, &group.interior);
      result.interior_pivots += sparse.one_by_one + sparse.two_by_two;
      result.interior_left += sparse.left;
      result.factor.positive_eigenvalues += sparse.positive;
      result.factor.negative_eigenvalues += sparse.negative;
      result.factor.rank += sparse.positive + sparse.negative;
    }
    // Factor the rest densely without the delayed-out rows until no zero pivot is left (and no
    // weak one where the update grows too much).
    delay_out.assign(size, 0);
    BlockInertia inertia;
    double growth = 0;
    for (bool first_try = true;; first_try = false) {
      if (!first_try) ++result.refactorizations;
      eliminated.clear();
      for (int i = 0; i < own_end; ++i)
        if (!delay_out[i] && !condensed[i]) eliminated.push_back(i);
      const int m = eliminated.size();
      factor.resize(static_cast<size_t>(std::max(m, 1)) * std::max(m, 1));
      eliminated_scale.resize(m);
      for (int j = 0; j < m; ++j) {
        eliminated_scale[j] = scale[eliminated[j]];
        for (int i = 0; i < m; ++i)
          factor[i + static_cast<size_t>(j) * m] = at(eliminated[i], eliminated[j]);
      }
      group.pivots.assign(std::max(m, 1), 0);
      work_.resize(std::max<size_t>(1, 64 * static_cast<size_t>(m)));
      if (m > 0)
        LAPACKE_dsytrf_work(LAPACK_COL_MAJOR, 'L', m, factor.data(), m, group.pivots.data(),
                            work_.data(), static_cast<int>(work_.size()));
      // An exact zero in D (dsytrf's INFO > 0) is a zero pivot like any tiny one.
      inertia = InertiaOfD(m, factor.data(), group.pivots.data(), eliminated_scale,
                           options.pivot_tolerance, 1.0 / options.growth_limit);
      bool can_delay = !last;
      for (int r : inertia.zero_rows)
        can_delay = can_delay && block_delays[eliminated[r]] < options.max_delays;
      if (!inertia.zero_rows.empty()) {
        if (!can_delay) {
          singular_ = true;
          result.factor.singular = true;
          result.factor.rank += inertia.positive + inertia.negative;
          result.zero_eigenvalues = inertia.zero;
          for (int i = 0; i < size; ++i) local_of[block_rows[i]] = -1;
          return result;
        }
        for (int r : inertia.zero_rows) delay_out[eliminated[r]] = 1;
        result.delayed_rows += inertia.zero_rows.size();
        continue;
      }
      // What the next block takes (local rows): those delayed out, then the border. C^T
      // (m x carried) from the block, W = S^-1 C^T, and C W.
      carried.clear();
      for (int i = 0; i < own_end; ++i)
        if (delay_out[i]) carried.push_back(i);
      for (int i = own_end; i < size; ++i) carried.push_back(i);
      const int carried_out = carried.size();
      coupling.resize(static_cast<size_t>(m) * carried_out);
      for (int j = 0; j < carried_out; ++j)
        for (int i = 0; i < m; ++i)
          coupling[i + static_cast<size_t>(j) * m] = at(eliminated[i], carried[j]);
      solved = coupling;
      if (carried_out > 0 && m > 0)
        LAPACKE_dsytrs_work(LAPACK_COL_MAJOR, 'L', m, carried_out, factor.data(), m,
                            group.pivots.data(), solved.data(), m);
      product.resize(static_cast<size_t>(carried_out) * carried_out);
      MatrixMap(product.data(), carried_out, carried_out).noalias() =
          ConstMatrixMap(coupling.data(), m, carried_out).transpose() *
          ConstMatrixMap(solved.data(), m, carried_out);
      // Growth: the update's entries against the rows' largest original entries.
      growth = 0;
      for (int j = 0; j < carried_out; ++j)
        for (int i = 0; i < carried_out; ++i) {
          const double entry = std::abs(product[i + static_cast<size_t>(j) * carried_out]);
          const double reference = std::max(scale[carried[i]], scale[carried[j]]);
          if (entry > 0) growth = std::max(growth, reference > 0 ? entry / reference : HUGE_VAL);
        }
      if (growth > options.growth_limit) {
        bool delay_weak = !last && !inertia.weak_rows.empty();
        for (int r : inertia.weak_rows)
          delay_weak = delay_weak && block_delays[eliminated[r]] < options.max_delays;
        if (delay_weak) {
          for (int r : inertia.weak_rows) delay_out[eliminated[r]] = 1;
          result.delayed_rows += inertia.weak_rows.size();
          continue;
        }
        ++result.growth_accepted;
      }
      result.largest_growth = std::max(result.largest_growth, growth);
      break;
    }
    // Accept: the group, and the Schur complement the next block takes.
    const int m = eliminated.size();
    result.dense_rows += m;
    group.eliminated.resize(m);
    for (int i = 0; i < m; ++i) group.eliminated[i] = block_rows[eliminated[i]];
    group.factor.assign(factor.begin(), factor.begin() + static_cast<size_t>(m) * m);
    const int carried_out = carried.size();
    group.carried_rows.resize(carried_out);
    for (int j = 0; j < carried_out; ++j) group.carried_rows[j] = block_rows[carried[j]];
    group.carried = solved;
    next_delayed.clear();
    next_delays.clear();
    for (int i = 0; i < own_end; ++i)
      if (delay_out[i]) {
        next_delayed.push_back(block_rows[i]);
        next_delays.push_back(block_delays[i] + 1);
      }
    next_base.resize(static_cast<size_t>(carried_out) * carried_out);
    for (int j = 0; j < carried_out; ++j)
      for (int i = 0; i < carried_out; ++i)
        next_base[i + static_cast<size_t>(j) * carried_out] =
            at(carried[i], carried[j]) - product[i + static_cast<size_t>(j) * carried_out];
    for (int i = 0; i < size; ++i) local_of[block_rows[i]] = -1;
    delayed.swap(next_delayed);
    delays.swap(next_delays);
    base.swap(next_base);
    base_rows = group.carried_rows;
    result.factor.rank += inertia.positive + inertia.negative;
    result.factor.positive_eigenvalues += inertia.positive;
    result.factor.negative_eigenvalues += inertia.negative;
  }
  return result;
}

void StageLdlt::SolveOnce(double* b) const {
  const int n = dimension();
  std::vector<double>& z = work_;
  z.resize(n);
  for (int p = 0; p < n; ++p) z[p] = b[partition_.row_at[p]];
  for (const Leaf& leaf : leaves_) z[leaf.partner] -= leaf.entry / leaf.pivot * z[leaf.row];
  std::vector<double>& local = correction_local_;
  // Forward: z_carried -= W^T z_eliminated; then z_eliminated = S^-1 z_eliminated.
  for (const Group& g : groups_) {
    g.interior.Forward(z.data());
    const int m = g.eliminated.size();
    local.resize(m);
    for (int i = 0; i < m; ++i) local[i] = z[g.eliminated[i]];
    for (size_t j = 0; j < g.carried_rows.size(); ++j) {
      const double* w = g.carried.data() + j * m;
      double dot = 0;
      for (int i = 0; i < m; ++i) dot += w[i] * local[i];
      z[g.carried_rows[j]] -= dot;
    }
    if (m > 0)
      LAPACKE_dsytrs_work(LAPACK_COL_MAJOR, 'L', m, 1, g.factor.data(), m, g.pivots.data(),
                          local.data(), m);
    for (int i = 0; i < m; ++i) z[g.eliminated[i]] = local[i];
  }
  // Backward: z_eliminated -= W z_carried.
  for (auto g = groups_.rbegin(); g != groups_.rend(); ++g) {
    const int m = g->eliminated.size();
    for (size_t j = 0; j < g->carried_rows.size(); ++j) {
      const double* w = g->carried.data() + j * m;
      const double x = z[g->carried_rows[j]];
      for (int i = 0; i < m; ++i) z[g->eliminated[i]] -= w[i] * x;
    }
    g->interior.Backward(z.data());
  }
  for (const Leaf& leaf : leaves_)
    z[leaf.row] = (z[leaf.row] - leaf.entry * z[leaf.partner]) / leaf.pivot;
  for (int p = 0; p < n; ++p) b[partition_.row_at[p]] = z[p];
}

SolveReport StageLdlt::Solve(const SymmetricMatrix& matrix, double* b) const {
  if (singular_) {
    SolveReport report;
    report.relative_residual = 1.0;
    return report;
  }
  return RefinedSolve(matrix, b, [this](double* v) { SolveOnce(v); }, &residual_, &correction_);
}

long long StageLdlt::factor_entries() const {
  long long entries = 0;
  for (const Group& g : groups_)
    entries += static_cast<long long>(g.eliminated.size()) * (g.eliminated.size() + 1) / 2 +
               static_cast<long long>(g.carried.size()) + g.interior.entries();
  return entries;
}

}  // namespace stsopt::linear_solver
