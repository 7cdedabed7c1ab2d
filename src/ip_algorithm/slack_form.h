// The NLP as the interior point method sees it (Waechter & Biegler 2006, section 3.4):
//   min f(x)  s.t.  g_j(x) = g_l,j for an equality row,  g_j(x) - s_k = 0 for an inequality row,
//   lower <= w <= upper,  w = (x, s),
// one slack s_k per inequality row (g_l < g_u), bounded by the row's bounds. A variable with
// x_l == x_u is fixed: held at its value, it takes no step and has no bound multipliers.
// Every other finite bound is relaxed outward by 1e-8 of max(1, |bound|), as IPOPT's
// bound_relax_factor does, so that a point resting on a bound still has an interior.
#pragma once

#include <string>
#include <vector>

#include "nlp/problem.h"

namespace stsopt::ip_algorithm {

struct SlackForm {
  int num_variables = 0;  // n, the NLP's x
  int num_rows = 0;       // m, the NLP's constraints
  std::vector<int> slack_of_row;      // per row: the slack's index in s, -1 for an equality
  std::vector<int> row_of_slack;      // per slack: its row
  std::vector<double> equality_value; // per row: g_l for an equality (unused otherwise)
  std::vector<char> fixed;            // per variable
  std::vector<double> lower, upper;   // per entry of w, relaxed; -inf / +inf where none
  int num_slacks() const { return static_cast<int>(row_of_slack.size()); }
  int size() const { return num_variables + num_slacks(); }  // of w
  bool HasLower(int i) const { return (i >= num_variables || !fixed[i]) && lower[i] > -1e300; }
  bool HasUpper(int i) const { return (i >= num_variables || !fixed[i]) && upper[i] < 1e300; }
};

// False (and `error`) for a row with neither bound or bounds the wrong way round.
bool BuildSlackForm(const nlp::Problem& problem, SlackForm* form, std::string* error);

}  // namespace stsopt::ip_algorithm
