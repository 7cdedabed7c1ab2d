// How IPOPT solves its KKT systems for each Backend: the linear solver options, and what must
// live around one OptimizeTNLP call.
#pragma once

#include <memory>

#include "nlp/problem.h"
#include "stsopt/solve.h"

namespace Ipopt {
class OptionsList;
}

namespace stsopt::solver {

// Sets IPOPT's linear_solver (and what goes with it) for `backend`.
void ConfigureKktSolver(Backend backend, Ipopt::OptionsList* options);

// Held while IPOPT runs: for kIpoptLdl and kIpoptStage the instances of our MA27-API solver,
// freed at the end; for kIpoptStage also `problem`'s stage order of IPOPT's main system.
class KktSolverSession {
 public:
  KktSolverSession(Backend backend, const nlp::Problem& problem);
  ~KktSolverSession();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace stsopt::solver
