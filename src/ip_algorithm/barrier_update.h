// The monotone (Fiacco-McCormick) barrier rule of Waechter & Biegler 2006 (section 3.1): once
// the barrier problem of mu is solved to kappa_epsilon mu, mu falls superlinearly,
//   mu <- max(mu_floor, min(kappa_mu mu, mu^theta_mu)),
// and the fraction-to-boundary parameter tau = max(tau_min, 1 - mu) follows it.
#pragma once

namespace stsopt::ip_algorithm {

inline constexpr double kBarrierSolvedFactor = 10;  // kappa_epsilon

// The next mu, never below `mu_floor`.
double NextBarrier(double mu, double mu_floor);
// tau of the fraction-to-boundary rule at mu.
double FractionToBoundaryTau(double mu);

}  // namespace stsopt::ip_algorithm
