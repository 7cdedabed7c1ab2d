#include "nlp/scaled_problem.h"

#include <cmath>
#include <cstdio>

namespace stsopt::nlp {
namespace {

bool CheckScales(const std::vector<double>& scales, int expected, const char* what,
                 std::string* error) {
  char message[160];
  if (static_cast<int>(scales.size()) != expected) {
    std::snprintf(message, sizeof(message), "scaling: %zu %s scales for %d %s", scales.size(),
                  what, expected, what);
    *error = message;
    return false;
  }
  for (size_t i = 0; i < scales.size(); ++i) {
    if (!(std::isfinite(scales[i]) && scales[i] > 0.0)) {
      std::snprintf(message, sizeof(message), "scaling: %s %zu has scale %g (must be > 0)", what,
                    i, scales[i]);
      *error = message;
      return false;
    }
  }
  return true;
}

}  // namespace

bool Scaling::FitsProblem(const Problem& problem, std::string* error) const {
  if (!CheckScales(variables, problem.num_variables(), "variable", error) ||
      !CheckScales(constraints, problem.num_constraints(), "constraint", error))
    return false;
  if (!(std::isfinite(objective) && objective > 0.0)) {
    *error = "scaling: the objective scale must be > 0";
    return false;
  }
  return true;
}

ScaledProblem::ScaledProblem(const Problem& problem, const Scaling& scaling)
    : problem_(problem), scaling_(scaling) {
  const SparsityPattern& jacobian = problem.JacobianPattern();
  jacobian_factor_.resize(jacobian.size());
  for (int k = 0; k < jacobian.size(); ++k)
    jacobian_factor_[k] =
        scaling.variables[jacobian.cols[k]] / scaling.constraints[jacobian.rows[k]];
  const SparsityPattern& hessian = problem.HessianPattern();
  hessian_factor_.resize(hessian.size());
  for (int k = 0; k < hessian.size(); ++k)
    hessian_factor_[k] = scaling.variables[hessian.rows[k]] * scaling.variables[hessian.cols[k]];
  x_.resize(problem.num_variables());
  multipliers_.resize(problem.num_constraints());
}

void ScaledProblem::Unscale(const double* scaled_x, std::vector<double>* x) const {
  for (size_t i = 0; i < x->size(); ++i) (*x)[i] = scaled_x[i] * scaling_.variables[i];
}

void ScaledProblem::VariableBounds(double* lower, double* upper) const {
  problem_.VariableBounds(lower, upper);
  for (int i = 0; i < num_variables(); ++i) {
    lower[i] /= scaling_.variables[i];  // infinities stay infinite
    upper[i] /= scaling_.variables[i];
  }
}

void ScaledProblem::ConstraintBounds(double* lower, double* upper) const {
  problem_.ConstraintBounds(lower, upper);
  for (int j = 0; j < num_constraints(); ++j) {
    lower[j] /= scaling_.constraints[j];
    upper[j] /= scaling_.constraints[j];
  }
}

void ScaledProblem::InitialPoint(double* x) const {
  problem_.InitialPoint(x);
  for (int i = 0; i < num_variables(); ++i) x[i] /= scaling_.variables[i];
}

double ScaledProblem::Objective(const double* x) const {
  Unscale(x, &x_);
  return problem_.Objective(x_.data()) / scaling_.objective;
}

void ScaledProblem::ObjectiveGradient(const double* x, double* gradient) const {
  Unscale(x, &x_);
  problem_.ObjectiveGradient(x_.data(), gradient);
  for (int i = 0; i < num_variables(); ++i)
    gradient[i] *= scaling_.variables[i] / scaling_.objective;
}

void ScaledProblem::Constraints(const double* x, double* g) const {
  Unscale(x, &x_);
  problem_.Constraints(x_.data(), g);
  for (int j = 0; j < num_constraints(); ++j) g[j] /= scaling_.constraints[j];
}

void ScaledProblem::JacobianValues(const double* x, double* values) const {
  Unscale(x, &x_);
  problem_.JacobianValues(x_.data(), values);
  for (size_t k = 0; k < jacobian_factor_.size(); ++k) values[k] *= jacobian_factor_[k];
}

void ScaledProblem::HessianValues(const double* x, double objective_factor,
                                  const double* multipliers, double* values) const {
  // D (sigma / f0 Hess f + sum_j lambda~_j / c_j Hess g_j) D.
  Unscale(x, &x_);
  for (int j = 0; j < num_constraints(); ++j)
    multipliers_[j] = multipliers[j] / scaling_.constraints[j];
  problem_.HessianValues(x_.data(), objective_factor / scaling_.objective, multipliers_.data(),
                         values);
  for (size_t k = 0; k < hessian_factor_.size(); ++k) values[k] *= hessian_factor_[k];
}

NlpIterate ScaledProblem::ToScaled(const NlpIterate& unscaled) const {
  NlpIterate scaled = unscaled;
  const double f0 = scaling_.objective;
  for (size_t i = 0; i < scaled.x.size(); ++i) scaled.x[i] /= scaling_.variables[i];
  for (size_t i = 0; i < scaled.bound_multipliers_lower.size(); ++i)
    scaled.bound_multipliers_lower[i] *= scaling_.variables[i] / f0;
  for (size_t i = 0; i < scaled.bound_multipliers_upper.size(); ++i)
    scaled.bound_multipliers_upper[i] *= scaling_.variables[i] / f0;
  for (size_t j = 0; j < scaled.constraint_multipliers.size(); ++j)
    scaled.constraint_multipliers[j] *= scaling_.constraints[j] / f0;
  return scaled;
}

NlpIterate ScaledProblem::FromScaled(const NlpIterate& scaled) const {
  NlpIterate unscaled = scaled;
  const double f0 = scaling_.objective;
  for (size_t i = 0; i < unscaled.x.size(); ++i) unscaled.x[i] *= scaling_.variables[i];
  for (size_t i = 0; i < unscaled.bound_multipliers_lower.size(); ++i)
    unscaled.bound_multipliers_lower[i] *= f0 / scaling_.variables[i];
  for (size_t i = 0; i < unscaled.bound_multipliers_upper.size(); ++i)
    unscaled.bound_multipliers_upper[i] *= f0 / scaling_.variables[i];
  for (size_t j = 0; j < unscaled.constraint_multipliers.size(); ++j)
    unscaled.constraint_multipliers[j] *= f0 / scaling_.constraints[j];
  return unscaled;
}

}  // namespace stsopt::nlp
