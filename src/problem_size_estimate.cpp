#include "stsopt/problem_size_estimate.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "transcription/collocation_problem.h"
#include "transcription/solver_frame.h"

namespace stsopt {
namespace {

constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;

// Every size of the transcription grows by the same amount per interval (each interval holds
// its own block of variables and rows), so two small transcriptions of the same scenario give
// the line through every N. With timed ends a larger N gives a few more intervals to the time
// phases, whose blocks are a little smaller: the line then slightly over-estimates.
constexpr int kSmallIntervals = 16;
constexpr int kLargerIntervals = 32;

ProblemSizeEstimate SizesOf(const Scenario& scenario) {
  const transcription::SolverFrame frame(scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  ProblemSizeEstimate sizes;
  sizes.variables = problem.num_variables();
  sizes.constraints = problem.num_constraints();
  sizes.jacobian_nonzeros = problem.JacobianPattern().size();
  sizes.hessian_nonzeros = problem.HessianPattern().size();
  return sizes;
}

Scenario WithIntervals(Scenario scenario, int intervals) {
  scenario.discretization.intervals = intervals;
  return scenario;
}

std::string GiB(double bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f GiB", bytes / kGiB);
  return text;
}

}  // namespace

double EstimatedSolveBytes(const ProblemSizeEstimate& sizes) {
  // IPOPT's KKT system: every variable and row, the Jacobian, the Hessian's lower triangle and
  // the diagonal.
  const double dimension = sizes.variables + sizes.constraints;
  const double kkt_nonzeros = sizes.jacobian_nonzeros + sizes.hessian_nonzeros + dimension;
  // The transcription is banded (stage by stage, nlp::StageStructure), so MUMPS' factor fills
  // in about as many entries again; MUMPS reserves its estimate of them plus IPOPT's
  // mumps_mem_percent (1000 %), i.e. 11 times.
  constexpr double kFillPerKktNonzero = 2.0;
  constexpr double kMumpsReserve = 11.0;
  const double factor_bytes = kFillPerKktNonzero * kkt_nonzeros * 8.0;
  // Triplets (value and two indices) of the KKT matrix in IPOPT and in MUMPS and of the
  // problem's own Jacobian and Hessian, and IPOPT's ~40 vectors of the full dimension.
  const double matrix_bytes = 3.0 * kkt_nonzeros * 16.0;
  const double vector_bytes = 40.0 * dimension * 8.0;
  // Measured (peak RSS over the first 5 iterations, paper): N 400 d 1 42 MB (estimate 28),
  // N 1600 d 1 122 MB (110), N 400 d 3 95 MB (85), N 800 d 5 318 MB (321). A harder solve
  // can take more: where pivots are delayed MUMPS asks IPOPT for more room and its reserve
  // doubles each time (the paper at N 400 reached 0.87 GB). So a refusal is sure to be right,
  // and a pass is a necessary condition only.
  return kMumpsReserve * factor_bytes + matrix_bytes + vector_bytes;
}

ProblemSizeEstimate EstimateProblemSize(const Scenario& scenario) {
  const int intervals = scenario.discretization.intervals;
  ProblemSizeEstimate estimate;
  if (intervals <= kLargerIntervals) {
    estimate = SizesOf(scenario);  // as cheap as the small ones: exact
  } else {
    const ProblemSizeEstimate small = SizesOf(WithIntervals(scenario, kSmallIntervals));
    const ProblemSizeEstimate larger = SizesOf(WithIntervals(scenario, kLargerIntervals));
    const double steps = double(intervals - kSmallIntervals) / (kLargerIntervals - kSmallIntervals);
    const auto line = [steps](double at_small, double at_larger) {
      return at_small + steps * (at_larger - at_small);
    };
    estimate.variables = line(small.variables, larger.variables);
    estimate.constraints = line(small.constraints, larger.constraints);
    estimate.jacobian_nonzeros = line(small.jacobian_nonzeros, larger.jacobian_nonzeros);
    estimate.hessian_nonzeros = line(small.hessian_nonzeros, larger.hessian_nonzeros);
  }
  estimate.bytes = EstimatedSolveBytes(estimate);
  return estimate;
}

double AvailableMemoryBytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    std::istringstream fields(line);
    std::string name;
    double kib = 0.0;
    if (fields >> name >> kib && name == "MemAvailable:") return kib * 1024.0;
  }
  return 0.0;
}

bool CheckMemoryEstimate(const Scenario& scenario, double memory_limit, std::string* error) {
  const double available = AvailableMemoryBytes();
  double limit = memory_limit > 0 ? memory_limit : available;
  std::string what = memory_limit > 0 ? "the memory limit" : "the memory available";
  if (memory_limit > 0 && available > 0 && available < memory_limit) {
    limit = available;
    what = "the memory available";
  }
  if (!(limit > 0)) return true;  // nothing known to compare with
  const ProblemSizeEstimate estimate = EstimateProblemSize(scenario);
  if (estimate.bytes <= limit) return true;
  const Discretization& d = scenario.discretization;
  if (error != nullptr) {
    char sizes[160];
    std::snprintf(sizes, sizeof(sizes), "%d intervals of degree %d (about %.3g variables, "
                  "%.3g constraints)", d.intervals, d.degree, estimate.variables,
                  estimate.constraints);
    *error = "discretization.intervals: " + std::string(sizes) + " need an estimated " +
             GiB(estimate.bytes) + " for IPOPT and its linear solver, more than " + what +
             " (" + GiB(limit) + "); use fewer intervals or a lower degree";
  }
  return false;
}

}  // namespace stsopt
