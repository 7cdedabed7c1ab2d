// An optimizer of an nlp::Problem, whichever it is: the settings every backend takes, the
// result every backend gives, and the interface Solve (solve.cpp) calls. Two implementations:
// IPOPT with one of three KKT solvers (ipopt_nlp_solver.h) and our own interior point method
// (stage_ipm_nlp_solver.h). What only one optimizer knows stays with it.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "nlp/problem.h"
#include "stsopt/solve.h"

namespace stsopt::solver {

struct NlpSolverSettings {
  int max_iterations = 3000;
  double tolerance = 1e-8;                   // on the scaled optimality error (IPOPT's tol)
  double complementarity_tolerance = 1e-10;  // on the unscaled complementarity
  int print_level = 0;  // 0: silent; IPOPT's print_level, stage-ipm one line an iteration if > 0
  std::function<void(const SolveProgress&)> progress;  // after each iteration, when set
  // Stop after the iteration that passes this instant (SolveOptions::time_limit); shared by a
  // cold retry. Unset: no limit.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  double time_limit = 0.0;  // [s] what the deadline came from, for the message
  // Keep IPOPT's adaptive barrier rule from falling back to its monotone mode, as a warm start
  // always does. Solve sets it on the cold start of a slow move (solve.cpp says why). Not
  // honoured by stage-ipm, whose adaptive rule keeps its fixed-mu fallback (barrier_update.h).
  bool never_monotone_barrier = false;
};

struct NlpSolverResult {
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

class NlpSolver {
 public:
  virtual ~NlpSolver() = default;
  // The optimizer's name for people (OptimizerName of its backend).
  virtual const char* name() const = 0;
  // `warm_start`, if not null and its x of the problem's size, is where the solve starts:
  // primal and dual with all three multiplier arrays, primal only with none; anything else is
  // kInvalidInput (nlp/warm_start.h).
  virtual NlpSolverResult Solve(const nlp::Problem& problem, const NlpSolverSettings& settings,
                                const NlpIterate* warm_start) const = 0;
};

// The optimizer of `backend`; `ipopt_options` are IPOPT's expert options (SolveOptions), which
// any other optimizer refuses: then null, and `error` says why.
std::unique_ptr<NlpSolver> MakeNlpSolver(Backend backend,
                                         const std::map<std::string, std::string>& ipopt_options,
                                         std::string* error);

}  // namespace stsopt::solver
