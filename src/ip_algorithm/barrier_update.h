// The monotone (Fiacco-McCormick) barrier rule of Waechter & Biegler 2006 (section 3.1): once
// the barrier problem of mu is solved to kappa_epsilon mu, mu falls superlinearly,
//   mu <- max(mu_floor, min(kappa_mu mu, mu^theta_mu)),
// and the fraction-to-boundary parameter tau = max(tau_min, 1 - mu) follows it.
// The adaptive rule (IPOPT's mu_strategy adaptive with the probing oracle, Nocedal, Waechter &
// Waltz 2009) sets mu afresh every iteration, in its free mode, from Mehrotra's probing:
//   mu = sigma mu_avg,  sigma = min(100, (mu_aff / mu_avg)^3),
// mu_avg the mean complementarity and mu_aff what the affine-scaling step would leave. A free
// iterate's KKT error must fall below 0.9999 of the largest of the last four (IPOPT's
// adaptive_mu_globalization kkt-error), else mu is fixed at 0.8 mu_avg until the barrier
// problem is solved to kappa_epsilon mu, and the free mode resumes (ip_solver.cpp). mu changes
// every free iteration, and the line search's filter is reset with it, as at every change.
#pragma once

namespace stsopt::ip_algorithm {

inline constexpr double kBarrierSolvedFactor = 10;  // kappa_epsilon

// The next mu, never below `mu_floor`.
double NextBarrier(double mu, double mu_floor);
// The probing rule's mu, within [mu_floor, mu_max].
double ProbingBarrier(double average, double affine, double mu_floor, double mu_max);
// tau of the fraction-to-boundary rule at mu.
double FractionToBoundaryTau(double mu);

}  // namespace stsopt::ip_algorithm
