#include "ip_algorithm/barrier_update.h"

#include <algorithm>
#include <cmath>

namespace stsopt::ip_algorithm {
namespace {

constexpr double kMonotoneStartFactor = 0.8;  // IPOPT's adaptive_mu_monotone_init_factor
constexpr size_t kProgressReferences = 4;     // IPOPT's adaptive_mu_kkterror_red_iters
constexpr double kProgressFactor = 0.9999;    // adaptive_mu_kkterror_red_fact
constexpr double kLargestBarrierFactor = 1e3;  // IPOPT's mu_max_fact

}  // namespace

double NextBarrier(double mu, double mu_floor) {
  constexpr double kKappaMu = 0.2, kThetaMu = 1.5;
  return std::max(mu_floor, std::min(kKappaMu * mu, std::pow(mu, kThetaMu)));
}

double ProbingBarrier(double average, double affine, double mu_floor, double mu_max) {
  constexpr double kSigmaMax = 100;
  const double ratio = average > 0 ? affine / average : 0.0;
  const double sigma = std::min(kSigmaMax, ratio * ratio * ratio);
  return std::min(mu_max, std::max(mu_floor, sigma * average));
}

double FractionToBoundaryTau(double mu) {
  constexpr double kTauMin = 0.99;
  return std::max(kTauMin, 1 - mu);
}

void BarrierMode::Start(bool adaptive, double tolerance, double complementarity_tolerance,
                        double mu, double average_complementarity) {
  adaptive_ = adaptive;
  free_ = adaptive;
  force_decrease_ = false;
  mu_floor_ = std::min(tolerance, complementarity_tolerance) / (kBarrierSolvedFactor + 1);
  mu_max_ = kLargestBarrierFactor * std::max(mu, average_complementarity);
  progress_references_.clear();
}

bool BarrierMode::Update(double kkt_error, double average_complementarity,
                         const std::function<double(double mu)>& barrier_error, double* mu) {
  bool changed = false;
  // The free mode's progress: its KKT error must fall below 0.9999 of the largest of the
  // last four free iterates' (IPOPT's adaptive_mu_globalization kkt-error).
  const bool progressed =
      progress_references_.size() < kProgressReferences ||
      kkt_error <= kProgressFactor * *std::max_element(progress_references_.begin(),
                                                       progress_references_.end());
  if (free_ && !progressed) {
    // No progress in the free mode: mu is fixed from here.
    free_ = false;
    *mu = std::max(mu_floor_, kMonotoneStartFactor * average_complementarity);
    changed = true;
  }
  if (free_) {
    progress_references_.push_back(kkt_error);
    if (progress_references_.size() > kProgressReferences)
      progress_references_.erase(progress_references_.begin());
    return changed;
  }
  // The barrier problem of mu solved well enough: back to the free mode, or (monotone rule)
  // the next mu, several if it stays solved.
  for (;;) {
    const double mu_error = barrier_error(*mu);
    if (*mu <= mu_floor_ || !(force_decrease_ || mu_error <= kBarrierSolvedFactor * *mu)) break;
    force_decrease_ = false;
    if (adaptive_) {
      free_ = true;
      progress_references_.clear();
      break;
    }
    *mu = NextBarrier(*mu, mu_floor_);
    changed = true;
  }
  return changed;
}

}  // namespace stsopt::ip_algorithm
