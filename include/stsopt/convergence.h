// How the discretization converges: one scenario solved on every combination of intervals,
// degree, aux_degree and grid, each solution verified in the time domain.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {

struct ConvergenceOptions {
  double alpha = 0.5;
  std::vector<int> intervals{25, 50, 100, 200, 400};
  std::vector<int> degrees{1, 2, 3};
  std::vector<int> aux_degrees{0, 1};
  std::vector<std::string> grids{kUniformGrid, kGradedGrid};  // graded with the scenario's grading
  int jobs = 1;  // worker processes, as for the Pareto sweep
  // Each case is capped: the fine, high-degree cases can stall for thousands of iterations
  // (regularisation climbing to 1e8 and beyond); such a case is reported as iteration_limit.
  SolveOptions solve = [] {
    SolveOptions options;
    options.max_iterations = 500;
    return options;
  }();
  // Called in the calling process after each case, with the number done so far.
  std::function<void(int done, int total)> progress;

  bool IsValid(std::string* error) const;
};

// One discretization and what it gives.
struct ConvergenceCase {
  Discretization discretization;
  SolveStatus status = SolveStatus::kFailed;
  std::string solver_status;
  double objective = 0.0;
  double final_time = 0.0;
  double energy_estimate = 0.0;  // the epigraph's E_T + E_H [J]
  double energy_true = 0.0;      // fine quadrature of max(P, gamma P) along the collocation states
  double energy_replay = 0.0;    // the same along the time-domain replay
  int iterations = 0;
  double wall_time = 0.0;        // [s] the solve
  Verification verification;     // of the converged solution

  bool converged() const { return status == SolveStatus::kConverged; }
  // 100 (estimate - true) / true: the epigraph's overestimate.
  double overestimate_percent() const;
  // The largest end-state error in length [m] (position, depth, rope) and in speed [m/s]
  // (speed, depth rate, rope rate) of the replay.
  double end_length_error() const;
  double end_speed_error() const;
};

struct ConvergenceStudy {
  Scenario scenario;  // as solved, alpha set, discretization aside
  std::vector<ConvergenceCase> cases;  // grid, degree, aux_degree, intervals nested in that order
  double wall_time = 0.0;
};

// Solves and verifies every combination. Invalid options give no cases and *error says why.
ConvergenceStudy RunConvergenceStudy(const Scenario& scenario, const ConvergenceOptions& options,
                                     std::string* error = nullptr);

}  // namespace stsopt
