#include "transcription/grid.h"

#include <cmath>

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

std::vector<double> GradedGrid(double x_start, double x_end, int intervals, double grading) {
  if (grading == 0.0) return UniformGrid(x_start, x_end, intervals);
  constexpr double kPi = 3.14159265358979323846;
  const double length = x_end - x_start;
  std::vector<double> x(intervals + 1);
  // The first half from x_start, the second as its mirror image from x_end.
  for (int k = 0; 2 * k <= intervals; ++k) {
    const double u = static_cast<double>(k) / intervals;
    const double unit = (1.0 - grading) * u + grading * 0.5 * (1.0 - std::cos(kPi * u));
    x[k] = x_start + length * unit;
    x[intervals - k] = x_end - length * unit;
  }
  if (intervals % 2 == 0) x[intervals / 2] = x_start + 0.5 * length;
  x[0] = x_start;
  x[intervals] = x_end;
  return x;
}

void SnapToStackEdges(const Scenario& scenario, std::vector<double>* grid) {
  // A grid point meant to be on a stack edge can miss it by a rounding (0.1 m is on the grid,
  // 100 mm may be off it by 1e-14), and then it has to clear the higher stack next to it.
  const double tolerance = 1e-9 * std::fabs(scenario.end.x - scenario.start.x);
  for (size_t k = 1; k + 1 < grid->size(); ++k)
    for (const Stack& stack : scenario.stacks)
      for (double edge : {stack.from, stack.to})
        if (std::fabs((*grid)[k] - edge) <= tolerance) (*grid)[k] = edge;
}

std::vector<double> GridOf(const Scenario& scenario) {
  const Discretization& d = scenario.discretization;
  std::vector<double> grid =
      d.grid == kGradedGrid
          ? GradedGrid(scenario.start.x, scenario.end.x, d.intervals, d.grading)
          : UniformGrid(scenario.start.x, scenario.end.x, d.intervals);
  SnapToStackEdges(scenario, &grid);
  return grid;
}

}  // namespace stsopt::transcription
