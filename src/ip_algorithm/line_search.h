// The backtracking filter line search of Waechter & Biegler 2006 (section 2.3, Algorithm A,
// steps ): from the fraction-to-boundary
// step alpha_max, halve alpha until the trial point is acceptable to the filter and either
//  - an f-type step (the switching condition holds and the point is nearly feasible,
//    theta <= theta_min): Armijo decrease of the barrier objective phi; or
//  - an h-type step: sufficient decrease of theta or of phi (then the filter is augmented).
// When the full step is rejected and it raised theta, up to 4 second-order corrections are
// tried first, each judged as the full step would be. Below alpha_min (where
// only the restoration phase, not built, could go on) it fails.
#pragma once

#include <functional>

#include "ip_algorithm/filter.h"

namespace stsopt::ip_algorithm {

struct LineSearchPoint {
  double theta = 0;  // ||c(w)||_1
  double phi = 0;    // the barrier objective
};

struct LineSearchInput {
  LineSearchPoint current;
  double directional_derivative = 0;  // grad phi^T dw
  double alpha_max = 1;
  double theta_max = 0, theta_min = 0;  // the largest theta accepted; the switching threshold
};

struct LineSearchOutcome {
  bool accepted = false;
  double alpha = 0;
  int trials = 0;
  bool filter_augmented = false;
  int correction = 0;  // the second-order correction taken (1..4), 0 for none
};

// `trial(alpha, &point)` evaluates w + alpha dw; false when the functions are not finite there.
// `correction(k, &point)` (may be empty) computes the k-th second-order correction from the
// last point evaluated and evaluates its step; false when it has none.
LineSearchOutcome FilterLineSearch(
    const LineSearchInput& input, Filter* filter,
    const std::function<bool(double alpha, LineSearchPoint* point)>& trial,
    const std::function<bool(int k, LineSearchPoint* point)>& correction = {});

}  // namespace stsopt::ip_algorithm
