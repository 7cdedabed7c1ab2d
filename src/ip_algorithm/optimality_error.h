// How far a primal-dual point is from the KKT conditions of the barrier problem of mu
// (Waechter & Biegler 2006, section 2.1, eq. 5): the dual infeasibility, the constraint
// violation and the complementarity, each in the infinity norm, and their scaled maximum
//   E_mu = max(dual / s_d, primal, complementarity / s_c),
// where s_d and s_c (>= 1) grow with the multipliers' mean size beyond s_max = 100, so that
// large multipliers of a degenerate problem do not hold the test back.
#pragma once

#include <vector>

#include "ip_algorithm/ip_iterate.h"

namespace stsopt::ip_algorithm {

struct OptimalityError {
  double dual = 0, primal = 0, complementarity = 0;  // unscaled
  double scaled = 0;                                  // E_mu
};

// `lagrangian_gradient` per entry of w (grad f + J^T y - z_lower + z_upper, its x part; -y
// less the bound multipliers for a slack), `constraints` c per row.
OptimalityError ComputeOptimalityError(const SlackForm& form, const IpIterate& iterate,
                                       const std::vector<double>& lagrangian_gradient,
                                       const std::vector<double>& constraints, double mu);

}  // namespace stsopt::ip_algorithm
