#include "solver/ipopt_nlp_solver.h"

#include <utility>

#include "solver/ipopt_solver.h"

namespace stsopt::solver {

nlp::SolverResult IpoptNlpSolver::Solve(const nlp::Problem& problem,
                                        const nlp::SolverSettings& settings,
                                        const NlpIterate* warm_start) const {
  IpoptSettings ipopt;
  static_cast<nlp::SolverSettings&>(ipopt) = settings;
  ipopt.backend = kkt_;
  ipopt.options = options_;
  // IpoptResult::stalled only steers the retry, which is over by now.
  return nlp::SolverResult(SolveWithIpopt(problem, ipopt, warm_start));
}

}  // namespace stsopt::solver
