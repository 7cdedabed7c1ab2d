// IPOPT's inertia correction (Waechter & Biegler 2006, Algorithm IC): factor the augmented
// system with the smallest delta_w >= 0 that gives it the inertia (n, m, 0), so that the step
// descends on the barrier problem; a singular matrix (a rank-deficient Jacobian) also gets
// delta_c = 1e-8 mu^(1/4) on the multipliers' diagonal. delta_w starts from a third of the
// last one that worked (1e-4 the first time), then grows 8x (100x until one has worked).
#pragma once

#include "ip_algorithm/augmented_system.h"

namespace stsopt::ip_algorithm {

struct InertiaOutcome {
  bool ok = false;         // factored with the right inertia (false: delta_w passed its cap)
  double delta_w = 0, delta_c = 0;
  int factorizations = 0;
};

class InertiaCorrection {
 public:
  InertiaOutcome Factor(AugmentedSystem* system, const double* hessian, const double* jacobian,
                        const double* sigma, double mu);
  double last_delta_w() const { return last_delta_w_; }

 private:
  double last_delta_w_ = 0;
};

}  // namespace stsopt::ip_algorithm
