#include "transcription/gauss_legendre.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace stsopt::transcription {

std::vector<double> GaussLegendrePoints(int degree) {
  // Golub-Welsch: the roots are the eigenvalues of the Jacobi matrix of the Legendre
  // three-term recurrence, with off-diagonal k / sqrt(4k^2 - 1) on [-1, 1].
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(degree, degree);
  for (int k = 1; k < degree; ++k) {
    const double beta = k / std::sqrt(4.0 * k * k - 1.0);
    jacobi(k, k - 1) = beta;
    jacobi(k - 1, k) = beta;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(jacobi, Eigen::EigenvaluesOnly);
  std::vector<double> points(degree);
  for (int i = 0; i < degree; ++i) points[i] = 0.5 * (solver.eigenvalues()(i) + 1.0);
  std::sort(points.begin(), points.end());
  return points;
}

}  // namespace stsopt::transcription
