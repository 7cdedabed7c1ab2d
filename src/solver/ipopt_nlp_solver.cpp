#include "solver/ipopt_nlp_solver.h"

#include <utility>

#include "solver/ipopt_solver.h"

namespace stsopt::solver {

const char* IpoptNlpSolver::name() const { return OptimizerName(kkt_); }

NlpSolverResult IpoptNlpSolver::Solve(const nlp::Problem& problem,
                                      const NlpSolverSettings& settings,
                                      const NlpIterate* warm_start) const {
  IpoptSettings ipopt;
  static_cast<NlpSolverSettings&>(ipopt) = settings;
  ipopt.backend = kkt_;
  ipopt.options = options_;
  // IpoptResult::stalled only steers the retry, which is over by now.
  return NlpSolverResult(SolveWithIpopt(problem, ipopt, warm_start));
}

}  // namespace stsopt::solver
