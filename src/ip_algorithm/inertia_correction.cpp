#include "ip_algorithm/inertia_correction.h"

#include <algorithm>
#include <cmath>

namespace stsopt::ip_algorithm {
namespace {

constexpr double kFirstDeltaW = 1e-4, kSmallestDeltaW = 1e-20, kLargestDeltaW = 1e40;
constexpr double kShrink = 1.0 / 3, kGrowFirst = 100, kGrow = 8;
constexpr double kDeltaC = 1e-8, kDeltaCExponent = 0.25;

bool RightInertia(const linear_solver::StageFactorResult& result, const AugmentedSystem& system) {
  return !result.factor.singular &&
         result.factor.negative_eigenvalues == system.expected_negative() &&
         result.factor.positive_eigenvalues == system.expected_positive();
}

}  // namespace

InertiaOutcome InertiaCorrection::Factor(AugmentedSystem* system, const double* hessian,
                                         const double* jacobian, const double* sigma,
                                         double mu) {
  InertiaOutcome outcome;
  linear_solver::StageFactorResult result =
      system->Factor(hessian, jacobian, sigma, 0.0, 0.0);
  ++outcome.factorizations;
  if (RightInertia(result, *system)) {
    outcome.ok = true;
    return outcome;
  }
  if (result.factor.singular) {
    outcome.delta_c = kDeltaC * std::pow(mu, kDeltaCExponent);
    result = system->Factor(hessian, jacobian, sigma, 0.0, outcome.delta_c);
    ++outcome.factorizations;
    if (RightInertia(result, *system)) {
      outcome.ok = true;
      return outcome;
    }
  }
  double delta_w = last_delta_w_ == 0 ? kFirstDeltaW
                                      : std::max(kSmallestDeltaW, kShrink * last_delta_w_);
  for (;;) {
    result = system->Factor(hessian, jacobian, sigma, delta_w, outcome.delta_c);
    ++outcome.factorizations;
    if (RightInertia(result, *system)) break;
    // Still singular with delta_w > 0: the Jacobian is rank-deficient.
    if (result.factor.singular && outcome.delta_c == 0)
      outcome.delta_c = kDeltaC * std::pow(mu, kDeltaCExponent);
    delta_w *= last_delta_w_ == 0 ? kGrowFirst : kGrow;
    if (delta_w > kLargestDeltaW) return outcome;
  }
  last_delta_w_ = delta_w;
  outcome.ok = true;
  outcome.delta_w = delta_w;
  return outcome;
}

}  // namespace stsopt::ip_algorithm
