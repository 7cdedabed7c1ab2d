#include "ip_algorithm/ip_iterate.h"

#include <algorithm>

namespace stsopt::ip_algorithm {

double PrimalStepToBoundary(const SlackForm& form, const std::vector<double>& w,
                            const std::vector<double>& dw, double tau) {
  double alpha = 1;
  for (int i = 0; i < form.size(); ++i) {
    if (dw[i] < 0 && form.HasLower(i))
      alpha = std::min(alpha, -tau * (w[i] - form.lower[i]) / dw[i]);
    if (dw[i] > 0 && form.HasUpper(i))
      alpha = std::min(alpha, tau * (form.upper[i] - w[i]) / dw[i]);
  }
  return alpha;
}

double DualStepToBoundary(const SlackForm& form, const IpIterate& iterate,
                          const std::vector<double>& dz_lower,
                          const std::vector<double>& dz_upper, double tau) {
  double alpha = 1;
  for (int i = 0; i < form.size(); ++i) {
    if (form.HasLower(i) && dz_lower[i] < 0)
      alpha = std::min(alpha, -tau * iterate.z_lower[i] / dz_lower[i]);
    if (form.HasUpper(i) && dz_upper[i] < 0)
      alpha = std::min(alpha, -tau * iterate.z_upper[i] / dz_upper[i]);
  }
  return alpha;
}

double AverageComplementarityAfter(const SlackForm& form, const IpIterate& iterate,
                                   const std::vector<double>& dw, double alpha_w,
                                   const std::vector<double>& dz_lower,
                                   const std::vector<double>& dz_upper, double alpha_z) {
  double sum = 0;
  int count = 0;
  for (int i = 0; i < form.size(); ++i) {
    const double w = iterate.w[i] + alpha_w * dw[i];
    if (form.HasLower(i)) {
      sum += (w - form.lower[i]) * (iterate.z_lower[i] + alpha_z * dz_lower[i]);
      ++count;
    }
    if (form.HasUpper(i)) {
      sum += (form.upper[i] - w) * (iterate.z_upper[i] + alpha_z * dz_upper[i]);
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}

double AverageComplementarity(const SlackForm& form, const IpIterate& iterate) {
  const std::vector<double> none(form.size(), 0.0);
  return AverageComplementarityAfter(form, iterate, none, 0.0, none, none, 0.0);
}

}  // namespace stsopt::ip_algorithm
