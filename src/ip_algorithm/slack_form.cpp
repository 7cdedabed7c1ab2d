#include "ip_algorithm/slack_form.h"

#include <algorithm>
#include <cmath>

namespace stsopt::ip_algorithm {
namespace {

constexpr double kBoundRelaxation = 1e-8;  // IPOPT's bound_relax_factor

double RelaxedLower(double bound) {
  return std::isfinite(bound) ? bound - kBoundRelaxation * std::max(1.0, std::abs(bound))
                              : -INFINITY;
}
double RelaxedUpper(double bound) {
  return std::isfinite(bound) ? bound + kBoundRelaxation * std::max(1.0, std::abs(bound))
                              : INFINITY;
}

}  // namespace

bool BuildSlackForm(const nlp::Problem& problem, SlackForm* form, std::string* error) {
  const int n = problem.num_variables(), m = problem.num_constraints();
  std::vector<double> x_l(n), x_u(n), g_l(m), g_u(m);
  problem.VariableBounds(x_l.data(), x_u.data());
  problem.ConstraintBounds(g_l.data(), g_u.data());
  *form = SlackForm{};
  form->num_variables = n;
  form->num_rows = m;
  form->fixed.assign(n, 0);
  form->slack_of_row.assign(m, -1);
  form->equality_value.assign(m, 0.0);
  for (int i = 0; i < n; ++i) {
    if (x_l[i] > x_u[i]) {
      *error = "variable " + std::to_string(i) + " has its lower bound above its upper bound";
      return false;
    }
    form->fixed[i] = x_l[i] == x_u[i];
    form->lower.push_back(form->fixed[i] ? x_l[i] : RelaxedLower(x_l[i]));
    form->upper.push_back(form->fixed[i] ? x_u[i] : RelaxedUpper(x_u[i]));
  }
  for (int j = 0; j < m; ++j) {
    if (g_l[j] > g_u[j] || (!std::isfinite(g_l[j]) && !std::isfinite(g_u[j]))) {
      *error = "row " + std::to_string(j) + " has no bounds or its bounds the wrong way round";
      return false;
    }
    if (g_l[j] == g_u[j]) {
      form->equality_value[j] = g_l[j];
      continue;
    }
    form->slack_of_row[j] = form->num_slacks();
    form->row_of_slack.push_back(j);
    form->lower.push_back(RelaxedLower(g_l[j]));
    form->upper.push_back(RelaxedUpper(g_u[j]));
  }
  return true;
}

}  // namespace stsopt::ip_algorithm
