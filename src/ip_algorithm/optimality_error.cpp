#include "ip_algorithm/optimality_error.h"

#include <algorithm>
#include <cmath>

namespace stsopt::ip_algorithm {

OptimalityError ComputeOptimalityError(const SlackForm& form, const IpIterate& iterate,
                                       const std::vector<double>& lagrangian_gradient,
                                       const std::vector<double>& constraints, double mu) {
  constexpr double kMultiplierScale = 100;  // s_max
  OptimalityError error;
  double z_sum = 0, y_sum = 0;
  int z_count = 0;
  for (int i = 0; i < form.size(); ++i) {
    if (i < form.num_variables && form.fixed[i]) continue;
    error.dual = std::max(error.dual, std::abs(lagrangian_gradient[i]));
    if (form.HasLower(i)) {
      error.complementarity =
          std::max(error.complementarity,
                   std::abs(iterate.z_lower[i] * (iterate.w[i] - form.lower[i]) - mu));
      z_sum += iterate.z_lower[i];
      ++z_count;
    }
    if (form.HasUpper(i)) {
      error.complementarity =
          std::max(error.complementarity,
                   std::abs(iterate.z_upper[i] * (form.upper[i] - iterate.w[i]) - mu));
      z_sum += iterate.z_upper[i];
      ++z_count;
    }
  }
  for (double c : constraints) error.primal = std::max(error.primal, std::abs(c));
  for (double y : iterate.y) y_sum += std::abs(y);
  const int rows = static_cast<int>(iterate.y.size());
  const double s_d = std::max(kMultiplierScale, (y_sum + z_sum) / std::max(1, rows + z_count)) /
                     kMultiplierScale;
  const double s_c = std::max(kMultiplierScale, z_sum / std::max(1, z_count)) / kMultiplierScale;
  error.scaled = std::max({error.dual / s_d, error.primal, error.complementarity / s_c});
  return error;
}

}  // namespace stsopt::ip_algorithm
