// Lagrange interpolation on a set of nodes of the unit interval.
#pragma once

#include <vector>

namespace stsopt::transcription {

class LagrangeBasis {
 public:
  explicit LagrangeBasis(std::vector<double> nodes);

  int size() const { return static_cast<int>(nodes_.size()); }
  const std::vector<double>& nodes() const { return nodes_; }

  // Weights w_r with p(tau) = sum_r w_r p(node_r) for any polynomial p of degree < size().
  std::vector<double> Values(double tau) const;
  // Weights with dp/dtau(tau) = sum_r w_r p(node_r).
  std::vector<double> Derivatives(double tau) const;

 private:
  std::vector<double> nodes_;
};

}  // namespace stsopt::transcription
