// The primal-dual point of the interior point method: w = (x, s) (slack_form.h), the
// constraint multipliers y (one per row, as the NLP's Lagrangian f + y^T g) and the bound
// multipliers z_lower, z_upper >= 0 (one per entry of w, 0 where there is no bound).
#pragma once

#include <vector>

#include "ip_algorithm/slack_form.h"

namespace stsopt::ip_algorithm {

struct IpIterate {
  std::vector<double> w, y, z_lower, z_upper;
};

// The largest alpha in (0, 1] with w + alpha dw keeping at least 1 - tau of every distance to
// a bound (the fraction-to-boundary rule).
double PrimalStepToBoundary(const SlackForm& form, const std::vector<double>& w,
                            const std::vector<double>& dw, double tau);
// The same for the bound multipliers (z + alpha dz >= (1 - tau) z).
double DualStepToBoundary(const SlackForm& form, const IpIterate& iterate,
                          const std::vector<double>& dz_lower,
                          const std::vector<double>& dz_upper, double tau);

// The mean of z (w - bound) over the bounds, now and after the step (alpha_w dw, alpha_z dz).
double AverageComplementarity(const SlackForm& form, const IpIterate& iterate);
double AverageComplementarityAfter(const SlackForm& form, const IpIterate& iterate,
                                   const std::vector<double>& dw, double alpha_w,
                                   const std::vector<double>& dz_lower,
                                   const std::vector<double>& dz_upper, double alpha_z);

}  // namespace stsopt::ip_algorithm
