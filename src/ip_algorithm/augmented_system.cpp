#include "ip_algorithm/augmented_system.h"

#include <algorithm>
#include <numeric>

namespace stsopt::ip_algorithm {
namespace {

int StageOf(const std::vector<int>& begin, int index) {
  return static_cast<int>(std::upper_bound(begin.begin(), begin.end(), index) - begin.begin()) -
         1;
}

}  // namespace

bool AugmentedSystem::Initialize(const nlp::Problem& problem, const SlackForm& form,
                                 std::string* error) {
  form_ = form;
  const nlp::StageStructure stages = problem.Stages();
  if (stages.num_stages() == 0) {
    *error = "the problem declares no stage structure, which the stage-ipm backend needs";
    return false;
  }
  const int n = form.num_variables, m = form.num_rows;
  const nlp::SparsityPattern& hessian = problem.HessianPattern();
  const nlp::SparsityPattern& jacobian = problem.JacobianPattern();
  hessian_count_ = hessian.size();
  jacobian_count_ = jacobian.size();
  hessian_rows_ = hessian.rows;
  hessian_cols_ = hessian.cols;
  jacobian_cols_ = jacobian.cols;
  // Triplets (1-based): the Hessian, the variables' diagonal, the Jacobian, the rows' diagonal.
  std::vector<int> rows, cols;
  for (int k = 0; k < hessian_count_; ++k)
    rows.push_back(hessian.rows[k] + 1), cols.push_back(hessian.cols[k] + 1);
  for (int i = 0; i < n; ++i) rows.push_back(i + 1), cols.push_back(i + 1);
  for (int k = 0; k < jacobian_count_; ++k)
    rows.push_back(n + jacobian.rows[k] + 1), cols.push_back(jacobian.cols[k] + 1);
  for (int j = 0; j < m; ++j) rows.push_back(n + j + 1), cols.push_back(n + j + 1);
  int bad_entry = 0;
  if (!matrix_.SetPattern(n + m, static_cast<int>(rows.size()), rows.data(), cols.data(),
                          &bad_entry)) {
    *error = "the problem's Hessian or Jacobian pattern has an entry outside its dimensions";
    return false;
  }
  values_.assign(rows.size(), 0.0);
  matrix_.SetValues(values_.data());

  // Stage order: each stage's variables, then its rows, in the NLP's order.
  std::vector<int> stage_of_row(n + m);
  for (int i = 0; i < n; ++i) stage_of_row[i] = StageOf(stages.variable_begin, i);
  for (int j = 0; j < m; ++j) stage_of_row[n + j] = StageOf(stages.row_begin, j);
  linear_solver::StagePartition partition;
  partition.row_at.resize(n + m);
  std::iota(partition.row_at.begin(), partition.row_at.end(), 0);
  std::stable_sort(partition.row_at.begin(), partition.row_at.end(),
                   [&](int a, int b) { return stage_of_row[a] < stage_of_row[b]; });
  partition.stage_begin.assign(stages.num_stages() + 1, 0);
  for (int stage : stage_of_row) ++partition.stage_begin[stage + 1];
  for (int k = 0; k < stages.num_stages(); ++k)
    partition.stage_begin[k + 1] += partition.stage_begin[k];
  std::string why;
  if (!ldlt_.Analyse(matrix_, std::move(partition), &why)) {
    *error = "the KKT matrix does not follow the problem's stage structure: " + why;
    return false;
  }
  slack_q_.assign(form.num_slacks(), 0.0);
  rhs_.assign(n + m, 0.0);
  return true;
}

linear_solver::StageFactorResult AugmentedSystem::Factor(const double* hessian,
                                                         const double* jacobian,
                                                         const double* sigma, double delta_w,
                                                         double delta_c) {
  const int n = form_.num_variables, m = form_.num_rows;
  const std::vector<char>& fixed = form_.fixed;
  double* value = values_.data();
  for (int k = 0; k < hessian_count_; ++k)
    *value++ = fixed[hessian_rows_[k]] || fixed[hessian_cols_[k]] ? 0.0 : hessian[k];
  for (int i = 0; i < n; ++i) *value++ = fixed[i] ? 1.0 : sigma[i] + delta_w;
  for (int k = 0; k < jacobian_count_; ++k)
    *value++ = fixed[jacobian_cols_[k]] ? 0.0 : jacobian[k];
  for (int j = 0; j < m; ++j) {
    const int slack = form_.slack_of_row[j];
    double d = delta_c;
    if (slack >= 0) {
      slack_q_[slack] = 1.0 / (sigma[n + slack] + delta_w);
      d += slack_q_[slack];
    }
    *value++ = -d;
  }
  matrix_.SetValues(values_.data());
  return ldlt_.Factor(matrix_, {});
}

linear_solver::SolveReport AugmentedSystem::Solve(const double* r_w, const double* c,
                                                  double* dw, double* dy) const {
  const int n = form_.num_variables, m = form_.num_rows;
  for (int i = 0; i < n; ++i) rhs_[i] = form_.fixed[i] ? 0.0 : -r_w[i];
  for (int j = 0; j < m; ++j) {
    const int slack = form_.slack_of_row[j];
    rhs_[n + j] = -(c[j] + (slack >= 0 ? slack_q_[slack] * r_w[n + slack] : 0.0));
  }
  const linear_solver::SolveReport report = ldlt_.Solve(matrix_, rhs_.data());
  std::copy(rhs_.begin(), rhs_.begin() + n, dw);
  std::copy(rhs_.begin() + n, rhs_.end(), dy);
  for (int k = 0; k < form_.num_slacks(); ++k)
    dw[n + k] = slack_q_[k] * (dy[form_.row_of_slack[k]] - r_w[n + k]);
  return report;
}

void BoundTerms(const SlackForm& form, const IpIterate& iterate, std::vector<double>* sigma) {
  std::vector<double>& out = *sigma;
  for (int i = 0; i < form.size(); ++i) {
    out[i] = 0;
    if (form.HasLower(i)) out[i] += iterate.z_lower[i] / (iterate.w[i] - form.lower[i]);
    if (form.HasUpper(i)) out[i] += iterate.z_upper[i] / (form.upper[i] - iterate.w[i]);
  }
}

void BarrierResidual(const SlackForm& form, const IpIterate& iterate,
                     const std::vector<double>& lagrangian, double mu, std::vector<double>* r_w) {
  std::vector<double>& out = *r_w;
  for (int i = 0; i < form.size(); ++i) {
    out[i] = lagrangian[i] + iterate.z_lower[i] - iterate.z_upper[i];
    if (form.HasLower(i)) out[i] -= mu / (iterate.w[i] - form.lower[i]);
    if (form.HasUpper(i)) out[i] += mu / (form.upper[i] - iterate.w[i]);
  }
}

void BoundMultiplierStep(const SlackForm& form, const IpIterate& iterate,
                         const std::vector<double>& dw, double mu, std::vector<double>* dz_lower,
                         std::vector<double>* dz_upper) {
  for (int i = 0; i < form.size(); ++i) {
    if (form.HasLower(i)) {
      const double slack = iterate.w[i] - form.lower[i];
      (*dz_lower)[i] = mu / slack - iterate.z_lower[i] - iterate.z_lower[i] / slack * dw[i];
    }
    if (form.HasUpper(i)) {
      const double slack = form.upper[i] - iterate.w[i];
      (*dz_upper)[i] = mu / slack - iterate.z_upper[i] + iterate.z_upper[i] / slack * dw[i];
    }
  }
}

}  // namespace stsopt::ip_algorithm
