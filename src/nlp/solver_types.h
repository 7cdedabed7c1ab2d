// What every optimizer of an nlp::Problem takes and gives, whichever it is: the settings and
// the result that the optimizer interface (solver/nlp_solver.h) and each optimizer behind it
// (IPOPT in solver/, stage-ipm in ip_algorithm/) share. What only one optimizer knows stays
// with it.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "stsopt/solve.h"

namespace stsopt::nlp {

struct SolverSettings {
  int max_iterations = 3000;
  double tolerance = 1e-8;                   // on the scaled optimality error (IPOPT's tol)
  double complementarity_tolerance = 1e-10;  // on the unscaled complementarity
  int print_level = 0;  // 0: silent; IPOPT's print_level, stage-ipm one line an iteration if > 0
  // Called, when set, at every iterate: the starting point (iteration 0), then after each
  // iteration, the last included. IPOPT's cold retry (ipopt_cold_retry.cpp) is a second run:
  // its reports start again at iteration 0 and elapsed 0, though the result counts both runs.
  std::function<void(const SolveProgress&)> progress;
  // Stop after the iteration that passes this instant (SolveOptions::time_limit); shared by a
  // cold retry. Unset: no limit.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  double time_limit = 0.0;  // [s] what the deadline came from, for the message
  // Keep IPOPT's adaptive barrier rule from falling back to its monotone mode, as a warm start
  // always does. Solve sets it on the cold start of a slow move (solve.cpp says why). Not
  // honoured by stage-ipm, whose adaptive rule keeps its fixed-mu fallback (barrier_update.h).
  bool never_monotone_barrier = false;
};

struct SolverResult {
  SolveStatus status = SolveStatus::kFailed;
  std::string status_name;  // the optimizer's own, e.g. IPOPT's ApplicationReturnStatus
  std::string message;
  int iterations = 0;
  double objective = 0.0;        // of the problem as the optimizer saw it
  double total_time = 0.0;       // [s] in the optimizer, our callbacks included
  double evaluation_time = 0.0;  // [s] in our callbacks
  double kkt_time = 0.0;         // [s] factorizations, solves, refinement of the KKT systems
  NlpIterate solution;           // primal and dual at the end
};

}  // namespace stsopt::nlp
