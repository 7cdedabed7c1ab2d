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
// problem is solved to kappa_epsilon mu, and the free mode resumes (BarrierMode). mu changes
// every free iteration, and the line search's filter is reset with it, as at every change.
#pragma once

#include <functional>
#include <vector>

namespace stsopt::ip_algorithm {

inline constexpr double kBarrierSolvedFactor = 10;  // kappa_epsilon

// The next mu, never below `mu_floor`.
double NextBarrier(double mu, double mu_floor);
// The probing rule's mu, within [mu_floor, mu_max].
double ProbingBarrier(double average, double affine, double mu_floor, double mu_max);
// tau of the fraction-to-boundary rule at mu.
double FractionToBoundaryTau(double mu);

// Which rule sets mu at an iteration: the adaptive rule's free mode (the probing rule, its mu
// set by the solver after the factorization) or the fixed mode (mu held until its barrier
// problem is solved, then the free mode again, or with the monotone rule the next mu).
class BarrierMode {
 public:
  // After the start: `tolerance` and `complementarity_tolerance` set the least mu, the start's
  // mu and mean complementarity the largest one the probing rule may give.
  void Start(bool adaptive, double tolerance, double complementarity_tolerance, double mu,
             double average_complementarity);
  // Before an iteration's step, with its KKT error (dual + primal + complementarity, unscaled),
  // its mean complementarity (AverageComplementarity, where the fixed mode starts mu) and
  // `barrier_error(mu)`, the scaled optimality error of the barrier problem of mu: switches the
  // mode and, in the fixed mode, updates `*mu`. True when it set mu (tau and the filter follow
  // it).
  bool Update(double kkt_error, double average_complementarity,
              const std::function<double(double mu)>& barrier_error, double* mu);
  // A tiny step ends the barrier problem of this mu, solved or not (at the next Update).
  void EndBarrierProblem() { force_decrease_ = true; }
  bool free() const { return free_; }
  // The probing rule's mu (ProbingBarrier) within this solve's bounds.
  double Probed(double average, double affine) const {
    return ProbingBarrier(average, affine, mu_floor_, mu_max_);
  }

 private:
  bool adaptive_ = true, free_ = true, force_decrease_ = false;
  double mu_floor_ = 0, mu_max_ = 0;
  std::vector<double> progress_references_;  // the KKT errors of the last free iterates
};

}  // namespace stsopt::ip_algorithm
