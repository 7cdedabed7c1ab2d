#include "solver/kkt_stage_order.h"

#include <algorithm>
#include <numeric>
#include <vector>

namespace stsopt::solver {
namespace {

// The stage whose range [begin[k], begin[k + 1]) holds `index`.
int StageOf(const std::vector<int>& begin, int index) {
  return static_cast<int>(std::upper_bound(begin.begin(), begin.end(), index) - begin.begin()) -
         1;
}

}  // namespace

std::optional<KktStageOrder> IpoptKktStageOrder(const nlp::Problem& problem) {
  const nlp::StageStructure stages = problem.Stages();
  if (stages.num_stages() == 0) return std::nullopt;
  const int n = problem.num_variables(), m = problem.num_constraints();
  std::vector<double> x_l(n), x_u(n), g_l(m), g_u(m);
  problem.VariableBounds(x_l.data(), x_u.data());
  problem.ConstraintBounds(g_l.data(), g_u.data());

  KktStageOrder order;
  std::vector<int> stage_of_row;  // by IPOPT's row
  for (int i = 0; i < n; ++i)
    if (x_l[i] != x_u[i]) {
      stage_of_row.push_back(StageOf(stages.variable_begin, i));
      ++order.free_variables;
    }
  std::vector<int> equality_stages, inequality_stages;
  for (int j = 0; j < m; ++j)
    (g_l[j] == g_u[j] ? equality_stages : inequality_stages)
        .push_back(StageOf(stages.row_begin, j));
  order.equalities = static_cast<int>(equality_stages.size());
  order.inequalities = static_cast<int>(inequality_stages.size());
  stage_of_row.insert(stage_of_row.end(), inequality_stages.begin(), inequality_stages.end());
  stage_of_row.insert(stage_of_row.end(), equality_stages.begin(), equality_stages.end());
  stage_of_row.insert(stage_of_row.end(), inequality_stages.begin(), inequality_stages.end());

  // Rows by stage, in IPOPT's order within a stage.
  linear_solver::StagePartition& partition = order.partition;
  partition.row_at.resize(stage_of_row.size());
  std::iota(partition.row_at.begin(), partition.row_at.end(), 0);
  std::stable_sort(partition.row_at.begin(), partition.row_at.end(),
                   [&](int a, int b) { return stage_of_row[a] < stage_of_row[b]; });
  const int num_stages = stages.num_stages();
  partition.stage_begin.assign(num_stages + 1, 0);
  for (int stage : stage_of_row) ++partition.stage_begin[stage + 1];
  for (int k = 0; k < num_stages; ++k) partition.stage_begin[k + 1] += partition.stage_begin[k];
  return order;
}

}  // namespace stsopt::solver
