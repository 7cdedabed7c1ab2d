// An optimizer of an nlp::Problem, whichever it is: the interface Solve (solve.cpp) calls, over
// the settings and result every backend shares (nlp/solver_types.h). Two implementations:
// IPOPT with one of three KKT solvers (ipopt_nlp_solver.h) and our own interior point method
// (stage_ipm_nlp_solver.h).
#pragma once

#include <map>
#include <memory>
#include <string>

#include "nlp/problem.h"
#include "nlp/solver_types.h"
#include "stsopt/solve.h"

namespace stsopt::solver {

class NlpSolver {
 public:
  virtual ~NlpSolver() = default;
  // `warm_start`, if not null and its x of the problem's size, is where the solve starts:
  // primal and dual with all three multiplier arrays, primal only with none; anything else is
  // kInvalidInput (nlp/warm_start.h).
  virtual nlp::SolverResult Solve(const nlp::Problem& problem,
                                  const nlp::SolverSettings& settings,
                                  const NlpIterate* warm_start) const = 0;
};

// The optimizer of `backend`; `ipopt_options` are IPOPT's expert options (SolveOptions), which
// any other optimizer refuses: then null, and `error` says why.
std::unique_ptr<NlpSolver> MakeNlpSolver(Backend backend,
                                         const std::map<std::string, std::string>& ipopt_options,
                                         std::string* error);

}  // namespace stsopt::solver
