#include "ip_algorithm/line_search.h"

#include <algorithm>
#include <cmath>

namespace stsopt::ip_algorithm {
namespace {

// Waechter & Biegler 2006, section 3.11 (IPOPT's defaults).
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kDelta = 1, kSTheta = 1.1, kSPhi = 2.3;
constexpr double kEta = 1e-4, kGammaAlpha = 0.05;
constexpr double kSmallestAlpha = 1e-16;

}  // namespace

LineSearchOutcome FilterLineSearch(
    const LineSearchInput& input, Filter* filter,
    const std::function<bool(double alpha, LineSearchPoint* point)>& trial) {
  const double theta = input.current.theta, phi = input.current.phi;
  const double gd = input.directional_derivative;
  double alpha_min = kGammaTheta;
  if (gd < 0) {
    alpha_min = std::min(kGammaTheta, kGammaPhi * theta / -gd);
    if (theta <= input.theta_min)
      alpha_min = std::min(alpha_min, kDelta * std::pow(theta, kSTheta) / std::pow(-gd, kSPhi));
  }
  alpha_min = std::max(kGammaAlpha * alpha_min, kSmallestAlpha);

  LineSearchOutcome outcome;
  for (double alpha = input.alpha_max; alpha >= alpha_min; alpha *= 0.5) {
    ++outcome.trials;
    LineSearchPoint point;
    if (!trial(alpha, &point)) continue;
    if (point.theta > input.theta_max || !filter->Acceptable(point.theta, point.phi)) continue;
    const bool switching =
        gd < 0 && alpha * std::pow(-gd, kSPhi) > kDelta * std::pow(theta, kSTheta);
    if (switching && theta <= input.theta_min) {
      if (point.phi <= phi + kEta * alpha * gd) {  // f-type: Armijo on phi
        outcome.accepted = true;
        outcome.alpha = alpha;
        return outcome;
      }
      continue;
    }
    if (point.theta <= (1 - kGammaTheta) * theta || point.phi <= phi - kGammaPhi * theta) {
      filter->Add((1 - kGammaTheta) * theta, phi - kGammaPhi * theta);
      outcome.accepted = true;
      outcome.alpha = alpha;
      outcome.filter_augmented = true;
      return outcome;
    }
  }
  return outcome;
}

}  // namespace stsopt::ip_algorithm
