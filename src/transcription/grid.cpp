#include "transcription/grid.h"

namespace stsopt::transcription {

std::vector<double> UniformGrid(double x_start, double x_end, int intervals) {
  std::vector<double> x(intervals + 1);
  const double length = x_end - x_start;
  // length * k / N rather than k * (length / N): grid points land exactly on stack edges such
  // as 0.1 when they should.
  for (int k = 0; k <= intervals; ++k) x[k] = x_start + length * k / intervals;
  x[intervals] = x_end;
  return x;
}

}  // namespace stsopt::transcription
