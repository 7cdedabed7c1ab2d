#include "ip_algorithm/barrier_update.h"

#include <algorithm>
#include <cmath>

namespace stsopt::ip_algorithm {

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

}  // namespace stsopt::ip_algorithm
