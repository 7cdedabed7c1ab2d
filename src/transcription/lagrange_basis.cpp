#include "transcription/lagrange_basis.h"

#include <utility>

namespace stsopt::transcription {

LagrangeBasis::LagrangeBasis(std::vector<double> nodes) : nodes_(std::move(nodes)) {}

std::vector<double> LagrangeBasis::Values(double tau) const {
  const int n = size();
  std::vector<double> w(n, 1.0);
  for (int r = 0; r < n; ++r)
    for (int m = 0; m < n; ++m)
      if (m != r) w[r] *= (tau - nodes_[m]) / (nodes_[r] - nodes_[m]);
  return w;
}

std::vector<double> LagrangeBasis::Derivatives(double tau) const {
  // Product rule on l_r(tau) = prod_{m != r} (tau - t_m) / (t_r - t_m); exact also at nodes.
  const int n = size();
  std::vector<double> w(n, 0.0);
  for (int r = 0; r < n; ++r) {
    for (int skip = 0; skip < n; ++skip) {
      if (skip == r) continue;
      double term = 1.0 / (nodes_[r] - nodes_[skip]);
      for (int m = 0; m < n; ++m)
        if (m != r && m != skip) term *= (tau - nodes_[m]) / (nodes_[r] - nodes_[m]);
      w[r] += term;
    }
  }
  return w;
}

}  // namespace stsopt::transcription
