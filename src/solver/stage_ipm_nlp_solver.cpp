#include "solver/stage_ipm_nlp_solver.h"

#include <utility>

#include "ip_algorithm/ip_solver.h"

namespace stsopt::solver {

nlp::SolverResult StageIpmNlpSolver::Solve(const nlp::Problem& problem,
                                           const nlp::SolverSettings& settings,
                                           const NlpIterate* warm_start) const {
  // The method's own settings (mu_init, bound pushes) keep their defaults.
  ip_algorithm::IpSettings own;
  static_cast<nlp::SolverSettings&>(own) = settings;
  // Its counts of factorizations and corrections are for its own tests (test_stage_ipm.cpp).
  return nlp::SolverResult(ip_algorithm::SolveWithStageIpm(problem, own, warm_start));
}

}  // namespace stsopt::solver
